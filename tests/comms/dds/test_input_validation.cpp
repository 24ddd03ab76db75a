#include "comms/dds/input_validation.hpp"

#include <doctest/doctest.h>

#include <limits>

#include "tests/comms/dds/sample_values.hpp"

namespace dds = aw::comms::dds;
namespace t = aw::comms::dds::testing;

namespace {
constexpr std::int64_t now = 1'700'000'000'000'000'000;
constexpr std::int64_t ms = 1'000'000;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST_CASE("a control input inside every range and fresh is accepted") {
  auto c = t::control_input(now - 10 * ms);
  CHECK_FALSE(dds::check_input(c, now).has_value());
  // The range ends themselves are allowed: full deflection is a legal input.
  c.pitch_stick = 1.0;
  c.roll_stick = -1.0;
  c.throttle = 0.0;
  c.brake_left = 1.0;
  CHECK_FALSE(dds::check_input(c, now).has_value());
}

TEST_CASE("a control input with NaN or infinity in any field is rejected as not finite") {
  double AeroWorks_ControlInput::*fields[] = {
      &AeroWorks_ControlInput::pitch_stick,  &AeroWorks_ControlInput::roll_stick,
      &AeroWorks_ControlInput::rudder_pedal, &AeroWorks_ControlInput::throttle,
      &AeroWorks_ControlInput::flaps_deg,    &AeroWorks_ControlInput::brake_left,
      &AeroWorks_ControlInput::brake_right};
  for (auto field : fields) {
    for (double bad : {nan, std::numeric_limits<double>::infinity()}) {
      auto c = t::control_input(now);
      c.*field = bad;
      CHECK(dds::check_input(c, now) == dds::InputFault::not_finite);
    }
  }
}

TEST_CASE("a stick beyond +/-1 or a throttle or brake outside 0..1 is out of range") {
  auto c = t::control_input(now);
  c.pitch_stick = 1.0000001;
  CHECK(dds::check_input(c, now) == dds::InputFault::out_of_range);
  c = t::control_input(now);
  c.rudder_pedal = -1.5;
  CHECK(dds::check_input(c, now) == dds::InputFault::out_of_range);
  c = t::control_input(now);
  c.throttle = -0.01;
  CHECK(dds::check_input(c, now) == dds::InputFault::out_of_range);
  c = t::control_input(now);
  c.brake_right = 2.0;
  CHECK(dds::check_input(c, now) == dds::InputFault::out_of_range);
  c = t::control_input(now);
  c.flaps_deg = 41.0;
  CHECK(dds::check_input(c, now) == dds::InputFault::out_of_range);
}

TEST_CASE("input stamps older than max_age or ahead of the clock are rejected") {
  const dds::InputLimits limits;  // 250 ms old, 50 ms ahead
  CHECK_FALSE(dds::check_input(t::control_input(now - 250 * ms), now, limits).has_value());
  CHECK(dds::check_input(t::control_input(now - 251 * ms), now, limits) == dds::InputFault::stale);
  CHECK(dds::check_input(t::control_input(now + 51 * ms), now, limits) ==
        dds::InputFault::from_future);
  CHECK(dds::check_input(t::motion_input(now - 1000 * ms), now, limits) == dds::InputFault::stale);
}

TEST_CASE("a motion input beyond 10 g or the rate limit, or with NaN, is rejected") {
  CHECK_FALSE(dds::check_input(t::motion_input(now), now).has_value());
  auto m = t::motion_input(now);
  m.f_head_body_mps2[2] = -10.01 * 9.80665;
  CHECK(dds::check_input(m, now) == dds::InputFault::out_of_range);
  m = t::motion_input(now);
  m.omega_head_body_radps[0] = -6.5;
  CHECK(dds::check_input(m, now) == dds::InputFault::out_of_range);
  m = t::motion_input(now);
  m.omega_head_body_radps[1] = nan;
  CHECK(dds::check_input(m, now) == dds::InputFault::not_finite);
}

TEST_CASE("input stamps at the ends of int64 are judged without overflow") {
  constexpr std::int64_t lowest = std::numeric_limits<std::int64_t>::min();
  constexpr std::int64_t highest = std::numeric_limits<std::int64_t>::max();
  constexpr std::int64_t age = 250 * ms;   // the default max_age
  constexpr std::int64_t ahead = 50 * ms;  // the default max_clock_ahead
  const auto judge = [](std::int64_t stamp, std::int64_t at) {
    return dds::check_input(t::control_input(stamp), at);
  };
  // Stamps far before now are stale, however far; far after it, from the future.
  CHECK(judge(lowest, now) == dds::InputFault::stale);
  CHECK(judge(now + lowest, now) == dds::InputFault::stale);
  CHECK(judge(0, now) == dds::InputFault::stale);
  CHECK(judge(-1, now) == dds::InputFault::stale);
  CHECK(judge(highest, now) == dds::InputFault::from_future);
  // The window's edges are inside it; one nanosecond past either is outside.
  CHECK_FALSE(judge(now - age, now).has_value());
  CHECK(judge(now - age - 1, now) == dds::InputFault::stale);
  CHECK_FALSE(judge(now + ahead, now).has_value());
  CHECK(judge(now + ahead + 1, now) == dds::InputFault::from_future);
  // A receiver clock at either end: the distance to the other end is 2^64 - 1 ns.
  CHECK(judge(highest, lowest) == dds::InputFault::from_future);
  CHECK(judge(lowest, highest) == dds::InputFault::stale);
  CHECK_FALSE(judge(lowest, lowest).has_value());
  CHECK_FALSE(judge(highest, highest).has_value());
  CHECK_FALSE(judge(highest - age, highest).has_value());
  CHECK(judge(highest - age - 1, highest) == dds::InputFault::stale);
  CHECK_FALSE(judge(lowest + ahead, lowest).has_value());
  CHECK(judge(lowest + ahead + 1, lowest) == dds::InputFault::from_future);
  // The motion input shares the same check.
  CHECK(dds::check_input(t::motion_input(lowest), now) == dds::InputFault::stale);
  CHECK(dds::check_input(t::motion_input(highest), now) == dds::InputFault::from_future);
}
