// Servo arm angle to pulse width and Pololu Maestro target (thesis 8.2.1):
//     pulse_us = neutral_pulse_us + trim_us + direction * us_per_deg * alpha_deg
//     target   = round(4 * pulse_us)          (quarter-microseconds, 6000 = 1500 us)
// The angle is clamped to the servo's limits first, so a target is always one that the
// limits allow, whatever comes in (NaN and infinities map to the neutral angle).
#pragma once

#include <array>
#include <cstdint>

#include "platform/geometry.hpp"

namespace aw::platform {

double pulse_us(const ServoChannel& channel, double alpha_rad);
// Inverse of pulse_us.
double angle_from_pulse_rad(const ServoChannel& channel, double pulse_us);

// Targets in channel order of the geometry's servos (servo i -> channels[i].channel).
std::array<std::uint16_t, kLegs> maestro_targets(const Geometry& geometry,
                                                 const PerLeg& servo_angles_rad);

}  // namespace aw::platform
