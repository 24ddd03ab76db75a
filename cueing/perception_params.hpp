// Parameters of the vestibular perception model used to score motion cues
// (cueing/vestibular.hpp). Defaults are the literature values:
//   semicircular canals (Telban & Cardullo 2005, NASA CR-2005-213747), per axis
//       w_perceived / w = (tau_a s / (tau_a s + 1)) (tau_L s / (tau_L s + 1))
//       tau_L = 5.73 s (long time constant), tau_a = 80 s (adaptation)
//   otoliths (Young & Meiry 1968), per axis of the specific force
//       f_perceived / f = K (tau_a s + 1) / ((tau_L s + 1)(tau_s s + 1))
//       K = 0.4, tau_a = 13.2 s, tau_L = 5.33 s, tau_s = 0.66 s
//   thresholds (Telban & Cardullo): rotation 3.0 / 3.6 / 2.6 deg/s (roll, pitch, yaw),
//       specific force 0.17 / 0.17 / 0.28 m/s^2 (x, y, z).
// Units: seconds, rad/s, m/s^2.
#pragma once

#include <array>

#include "common/units.hpp"

namespace aw::cueing {

struct PerceptionParams {
  double canal_long_time_constant_s = 5.73;
  double canal_adaptation_time_constant_s = 80.0;
  double otolith_gain = 0.4;
  double otolith_lead_time_constant_s = 13.2;
  double otolith_long_time_constant_s = 5.33;
  double otolith_short_time_constant_s = 0.66;
  std::array<double, 3> rotation_threshold_radps = {3.0 * units::deg, 3.6 * units::deg,
                                                    2.6 * units::deg};
  std::array<double, 3> specific_force_threshold_mps2 = {0.17, 0.17, 0.28};
};

}  // namespace aw::cueing
