#include "cueing/cab_cue.hpp"

#include "cueing/classical_washout.hpp"

namespace aw::cueing {

CabCue cab_cue(const platform::Pose& now, const platform::Pose& previous,
               const platform::Pose& before_previous, double t, double g) {
  const Eigen::Vector3d a_w = (now.p_w_m - 2.0 * previous.p_w_m + before_previous.p_w_m) / (t * t);
  const Eigen::Matrix3d r = platform::rotation_wb(now.roll_rad, now.pitch_rad, now.yaw_rad);
  const Eigen::Vector3d beta_rate((now.roll_rad - previous.roll_rad) / t,
                                  (now.pitch_rad - previous.pitch_rad) / t,
                                  (now.yaw_rad - previous.yaw_rad) / t);
  CabCue cue;
  cue.f_b_mps2 = r.transpose() * (a_w - Eigen::Vector3d(0.0, 0.0, g));
  cue.omega_b_radps = euler_to_body_rates(now.roll_rad, now.pitch_rad) * beta_rate;
  return cue;
}

}  // namespace aw::cueing
