#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "common/units.hpp"
#include "platform/servo_pulse.hpp"
#include "reference_platforms.hpp"

using namespace aw::platform;
using aw::units::deg;

TEST_CASE("pulse mapping: 1500 us at neutral, 10 us per degree, sign by mounting, trim added") {
  ServoChannel c;  // 1500 us, 10 us/deg, direction +1, no trim
  CHECK(pulse_us(c, 0.0) == doctest::Approx(1500.0));
  CHECK(pulse_us(c, 10.0 * deg) == doctest::Approx(1600.0));
  c.direction = -1;
  CHECK(pulse_us(c, 10.0 * deg) == doctest::Approx(1400.0));
  c.trim_us = 12.5;
  CHECK(pulse_us(c, 10.0 * deg) == doctest::Approx(1412.5));
  CHECK(angle_from_pulse_rad(c, pulse_us(c, 0.3)) == doctest::Approx(0.3));
}

TEST_CASE("Maestro targets are quarter-microseconds, in limits whatever the angle") {
  const Geometry& g = testing::model();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  PerLeg angles{0.0, 10.0 * deg, -10.0 * deg, 1e9, -std::numeric_limits<double>::infinity(), nan};
  const auto t = maestro_targets(g, angles);
  CHECK(t[0] == 6000);      // 1500 us (Pololu: target 6000 = 1500 us)
  CHECK(t[1] == 4 * 1400);  // servo 1 is mounted mirrored (direction -1)
  CHECK(t[2] == 4 * 1400);  // servo 2 direction +1, -10 deg
  CHECK(t[3] == 4 * 900);   // clamped to +60 deg, direction -1: 1500 - 600 us
  CHECK(t[4] == 6000);      // not a number to follow: the neutral angle
  CHECK(t[5] == 6000);      // NaN: the neutral angle
  angles[4] = -1e9;
  CHECK(maestro_targets(g, angles)[4] == 4 * 900);  // clamped to -60 deg, direction +1
}
