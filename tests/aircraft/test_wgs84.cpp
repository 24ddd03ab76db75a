#include <doctest/doctest.h>

#include <numbers>

#include "aircraft/wgs84.hpp"

namespace wgs84 = aw::aircraft::wgs84;

TEST_CASE("Somigliana normal gravity matches WGS-84's published equator and pole values") {
  // NIMA TR8350.2 table 3.4: gamma_e = 9.7803253359, gamma_p = 9.8321849378 m/s^2.
  CHECK(wgs84::normal_gravity_somigliana(0.0) == doctest::Approx(9.7803253359).epsilon(1e-6));
  CHECK(wgs84::normal_gravity_somigliana(std::numbers::pi / 2) ==
        doctest::Approx(9.8321849378).epsilon(1e-6));
}
