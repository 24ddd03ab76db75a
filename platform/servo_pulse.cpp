#include "platform/servo_pulse.hpp"

#include <algorithm>
#include <cmath>

#include "common/units.hpp"

namespace aw::platform {

double pulse_us(const ServoChannel& c, double alpha_rad) {
  return c.neutral_pulse_us + c.trim_us + c.direction * c.us_per_deg * units::to_deg(alpha_rad);
}

double angle_from_pulse_rad(const ServoChannel& c, double pulse) {
  return units::from_deg((pulse - c.neutral_pulse_us - c.trim_us) / (c.direction * c.us_per_deg));
}

std::array<std::uint16_t, kLegs> maestro_targets(const Geometry& geometry,
                                                 const PerLeg& servo_angles_rad) {
  const RotaryServos& sv = geometry.servos;
  std::array<std::uint16_t, kLegs> targets{};
  for (std::size_t i = 0; i < kLegs; ++i) {
    double alpha = servo_angles_rad[i];
    if (!std::isfinite(alpha)) alpha = sv.neutral_angle_rad;
    alpha = std::clamp(alpha, sv.min_angle_rad, sv.max_angle_rad);
    // The loader checked that the limits map to 500..2500 us, so this fits 14 bits.
    const double quarter_us = std::round(4.0 * pulse_us(sv.channels[i], alpha));
    targets[i] = static_cast<std::uint16_t>(std::clamp(quarter_us, 2000.0, 10000.0));
  }
  return targets;
}

}  // namespace aw::platform
