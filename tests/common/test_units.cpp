#include <doctest/doctest.h>

#include <numbers>
#include <stdexcept>

#include "common/units.hpp"

using aw::units::Dimension;
using aw::units::parse_quantity;

TEST_CASE("unit constants are the exact international definitions") {
  CHECK(aw::units::ft == 0.3048);
  CHECK(aw::units::kt * 3600.0 == doctest::Approx(1852.0).epsilon(1e-15));
  // 1 slug accelerates at 1 ft/s^2 under 1 lbf: 14.5939029 kg (NIST SP 811).
  CHECK(aw::units::slug == doctest::Approx(14.5939029372).epsilon(1e-10));
}

TEST_CASE("a bare number is SI, a suffixed number is converted") {
  CHECK(parse_quantity("12.5", Dimension::speed) == 12.5);
  CHECK(parse_quantity("502ft/s", Dimension::speed) == doctest::Approx(153.0096));
  CHECK(parse_quantity("100kt", Dimension::speed) == doctest::Approx(51.4444444));
  CHECK(parse_quantity("3deg", Dimension::angle) == doctest::Approx(3.0 * std::numbers::pi / 180));
  CHECK(parse_quantity("-90deg/s", Dimension::angular_rate) ==
        doctest::Approx(-std::numbers::pi / 2));
  CHECK(parse_quantity("1000ft", Dimension::length) == doctest::Approx(304.8));
  CHECK(parse_quantity("0.3rad/s", Dimension::angular_rate) == 0.3);
}

TEST_CASE("a wrong or foreign suffix is rejected with the accepted list") {
  CHECK_THROWS_WITH_AS(parse_quantity("3ft", Dimension::angle),
                       "'3ft': unknown unit 'ft' (accepted: deg, rad)", std::invalid_argument);
  CHECK_THROWS_AS(parse_quantity("fast", Dimension::speed), std::invalid_argument);
  CHECK_THROWS_AS(parse_quantity("", Dimension::speed), std::invalid_argument);
  CHECK_THROWS_AS(parse_quantity("nan", Dimension::speed), std::invalid_argument);
  CHECK_THROWS_AS(parse_quantity("inf", Dimension::length), std::invalid_argument);
}
