// Acceptance test for samples from outside the simulator (ControlInput, MotionInput).
// A sample is rejected when any value is not finite, out of its physical range, or its
// stamp is older than max_age or further in the future than max_clock_ahead (the sender's
// and receiver's clocks are assumed synchronised to a few milliseconds, e.g. by NTP/PTP).
// Rejected samples are counted and never passed on.
//
// Ranges: sticks and pedals -1..+1 and throttle and brakes 0..1 (their definition in the
// IDL); flaps 0..max_flaps_deg; specific force at most max_specific_force_mps2 per axis
// (10 g: beyond any aircraft the platform could cue); angular rate at most
// max_angular_rate_radps per axis.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "aeroworks_topics.h"
#include "common/units.hpp"

namespace aw::comms::dds {

enum class InputFault { not_finite, out_of_range, stale, from_future };
inline constexpr std::size_t input_fault_count = 4;
const char* to_string(InputFault fault);

struct InputLimits {
  std::chrono::nanoseconds max_age = std::chrono::milliseconds(250);
  std::chrono::nanoseconds max_clock_ahead = std::chrono::milliseconds(50);
  double max_flaps_deg = 40.0;
  double max_specific_force_mps2 = 10.0 * aw::units::g0;
  double max_angular_rate_radps = 6.0;
};

// The first fault found, or nothing for an acceptable sample. now_ns: receiver's wall clock.
std::optional<InputFault> check_input(const AeroWorks_ControlInput& in, std::int64_t now_ns,
                                      const InputLimits& limits = {});
std::optional<InputFault> check_input(const AeroWorks_MotionInput& in, std::int64_t now_ns,
                                      const InputLimits& limits = {});

// Counts of accepted and rejected samples, one count per fault.
struct InputCounters {
  std::uint64_t accepted = 0;
  std::array<std::uint64_t, input_fault_count> rejected{};
  std::uint64_t rejected_total() const;
  std::uint64_t rejected_for(InputFault f) const { return rejected[static_cast<std::size_t>(f)]; }
};

}  // namespace aw::comms::dds
