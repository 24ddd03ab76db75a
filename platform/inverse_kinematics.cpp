#include "platform/inverse_kinematics.hpp"

#include <cmath>
#include <limits>

namespace aw::platform {

double servo_arm_angle(double arm_length_m, double rod_length_m, double beta_rad,
                       const Eigen::Vector3d& leg_w_m) {
  const double a = arm_length_m;
  const double s = rod_length_m;
  const double big_l = leg_w_m.squaredNorm() - (s * s - a * a);
  const double big_m = -2.0 * a * leg_w_m.z();
  const double big_n =
      2.0 * a * (std::cos(beta_rad) * leg_w_m.x() + std::sin(beta_rad) * leg_w_m.y());
  const double r2 = big_m * big_m + big_n * big_n;
  const double c2 = r2 - big_l * big_l;
  if (!(c2 >= 0.0) || !(r2 > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  // asin(L/r) - atan2(N, M) written as one atan2: with theta = asin(L/r) (cos theta = c/r)
  // and phi = atan2(N, M), sin(theta - phi) r^2 = L M - c N, cos(theta - phi) r^2 = c M + L N.
  const double c = std::sqrt(c2);
  return std::atan2(big_l * big_m - c * big_n, c * big_m + big_l * big_n);
}

InverseKinematics inverse_kinematics(const Geometry& geometry, const Eigen::Vector3d& p_w_m,
                                     const Eigen::Matrix3d& r_wb) {
  InverseKinematics ik;
  const bool rotary = geometry.type == ActuatorType::rotary_servo;
  for (std::size_t i = 0; i < kLegs; ++i) {
    const Eigen::Vector3d a_i = p_w_m + r_wb * geometry.platform_b_m[i];  // thesis eq. 3.1
    const Eigen::Vector3d leg = a_i - geometry.base_w_m[i];
    ik.platform_w_m[i] = a_i;
    ik.leg_lengths_m[i] = leg.norm();  // thesis eq. 3.10
    if (rotary) {
      const RotaryServos& sv = geometry.servos;
      const double alpha =
          servo_arm_angle(sv.arm_length_m, sv.rod_length_m, sv.arm_plane_angle_rad[i], leg);
      ik.servo_angles_rad[i] = alpha;
      if (std::isnan(alpha)) {
        ik.reachable = false;
        ik.rod_base_w_m[i] = geometry.base_w_m[i];
      } else {
        ik.rod_base_w_m[i] = horn_tip_w_m(geometry, i, alpha);
      }
    } else {
      ik.servo_angles_rad[i] = 0.0;
      ik.rod_base_w_m[i] = geometry.base_w_m[i];
    }
  }
  return ik;
}

InverseKinematics inverse_kinematics(const Geometry& geometry, const Pose& pose) {
  return inverse_kinematics(geometry, pose.p_w_m, rotation_wb(pose));
}

PerLeg actuator_positions(const Geometry& geometry, const InverseKinematics& ik) {
  return geometry.type == ActuatorType::rotary_servo ? ik.servo_angles_rad : ik.leg_lengths_m;
}

}  // namespace aw::platform
