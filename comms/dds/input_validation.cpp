#include "comms/dds/input_validation.hpp"

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <numeric>

namespace aw::comms::dds {
namespace {

bool all_finite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

bool within(double v, double lo, double hi) {
  return v >= lo && v <= hi;
}

// A limit as an unsigned distance; a negative one (nonsense) as zero.
std::uint64_t distance_limit(std::chrono::nanoseconds limit) {
  return limit.count() > 0 ? static_cast<std::uint64_t>(limit.count()) : 0;
}

// Stale when the stamp is more than max_age before now, from the future when it is more
// than max_clock_ahead after it. The distance between two int64 values always fits in
// uint64 (unsigned arithmetic wraps, it does not overflow), so a peer's stamp of INT64_MIN
// or INT64_MAX is judged like any other instead of overflowing now - stamp.
std::optional<InputFault> check_stamp(std::int64_t stamp_ns, std::int64_t now_ns,
                                      const InputLimits& limits) {
  const auto stamp = static_cast<std::uint64_t>(stamp_ns);
  const auto now = static_cast<std::uint64_t>(now_ns);
  if (stamp_ns <= now_ns) {
    if (now - stamp > distance_limit(limits.max_age)) return InputFault::stale;
  } else if (stamp - now > distance_limit(limits.max_clock_ahead)) {
    return InputFault::from_future;
  }
  return std::nullopt;
}

}  // namespace

const char* to_string(InputFault fault) {
  switch (fault) {
    case InputFault::not_finite: return "not finite";
    case InputFault::out_of_range: return "out of range";
    case InputFault::stale: return "stale";
    case InputFault::from_future: return "stamped in the future";
  }
  return "unknown";
}

std::optional<InputFault> check_input(const AeroWorks_ControlInput& in, std::int64_t now_ns,
                                      const InputLimits& limits) {
  if (!all_finite({in.pitch_stick, in.roll_stick, in.rudder_pedal, in.throttle, in.flaps_deg,
                   in.brake_left, in.brake_right})) {
    return InputFault::not_finite;
  }
  const bool in_range = within(in.pitch_stick, -1, 1) && within(in.roll_stick, -1, 1) &&
                        within(in.rudder_pedal, -1, 1) && within(in.throttle, 0, 1) &&
                        within(in.flaps_deg, 0, limits.max_flaps_deg) &&
                        within(in.brake_left, 0, 1) && within(in.brake_right, 0, 1);
  if (!in_range) return InputFault::out_of_range;
  return check_stamp(in.stamp_ns, now_ns, limits);
}

std::optional<InputFault> check_input(const AeroWorks_MotionInput& in, std::int64_t now_ns,
                                      const InputLimits& limits) {
  const double* f = in.f_head_body_mps2;
  const double* w = in.omega_head_body_radps;
  if (!all_finite({f[0], f[1], f[2], w[0], w[1], w[2]})) return InputFault::not_finite;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(f[i]) > limits.max_specific_force_mps2 ||
        std::abs(w[i]) > limits.max_angular_rate_radps) {
      return InputFault::out_of_range;
    }
  }
  return check_stamp(in.stamp_ns, now_ns, limits);
}

std::uint64_t InputCounters::rejected_total() const {
  return std::accumulate(rejected.begin(), rejected.end(), std::uint64_t{0});
}

}  // namespace aw::comms::dds
