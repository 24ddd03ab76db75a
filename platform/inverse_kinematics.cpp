#include "platform/inverse_kinematics.hpp"

#include <cmath>
#include <limits>

namespace aw::platform {

namespace {

struct ArmSolution {
  double angle_rad;
  double cos_angle;
  double sin_angle;
};

// N cos(alpha) + M sin(alpha) = L (header comment), given cos and sin of beta.
ArmSolution solve_arm(double a, double s, double cos_beta, double sin_beta,
                      const Eigen::Vector3d& leg) {
  const double big_l = leg.squaredNorm() - (s * s - a * a);
  const double big_m = -2.0 * a * leg.z();
  const double big_n = 2.0 * a * (cos_beta * leg.x() + sin_beta * leg.y());
  const double r2 = big_m * big_m + big_n * big_n;
  const double c2 = r2 - big_l * big_l;
  if (!(c2 >= 0.0) || !(r2 > 0.0)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  }
  // asin(L/r) - atan2(N, M) written as one atan2: with theta = asin(L/r) (cos theta = c/r)
  // and phi = atan2(N, M), r^2 sin(theta - phi) = L M - c N and r^2 cos(theta - phi) =
  // c M + L N; the same two numbers over r^2 are the arm's sine and cosine.
  const double c = std::sqrt(c2);
  const double y = big_l * big_m - c * big_n;
  const double x = c * big_m + big_l * big_n;
  return {std::atan2(y, x), x / r2, y / r2};
}

}  // namespace

double servo_arm_angle(double arm_length_m, double rod_length_m, double beta_rad,
                       const Eigen::Vector3d& leg_w_m) {
  return solve_arm(arm_length_m, rod_length_m, std::cos(beta_rad), std::sin(beta_rad), leg_w_m)
      .angle_rad;
}

bool solve_leg(const Geometry& geometry, std::size_t i, const Eigen::Vector3d& p_w_m,
               const Eigen::Matrix3d& r_wb, InverseKinematics& ik) {
  const Eigen::Vector3d a_i = p_w_m + r_wb * geometry.platform_b_m[i];  // thesis eq. 3.1
  const Eigen::Vector3d leg = a_i - geometry.base_w_m[i];
  ik.platform_w_m[i] = a_i;
  ik.leg_lengths_m[i] = leg.norm();  // thesis eq. 3.10
  if (geometry.type != ActuatorType::rotary_servo) {
    ik.servo_angles_rad[i] = 0.0;
    ik.rod_base_w_m[i] = geometry.base_w_m[i];
    return true;
  }
  const RotaryServos& sv = geometry.servos;
  const double cb = sv.arm_plane_cos[i], sb = sv.arm_plane_sin[i];
  const ArmSolution arm = solve_arm(sv.arm_length_m, sv.rod_length_m, cb, sb, leg);
  ik.servo_angles_rad[i] = arm.angle_rad;
  if (std::isnan(arm.angle_rad)) {
    ik.reachable = false;
    ik.rod_base_w_m[i] = geometry.base_w_m[i];
    return false;
  }
  // H_i(alpha), geometry.hpp.
  const double a = sv.arm_length_m;
  ik.rod_base_w_m[i] = geometry.base_w_m[i] +
                       a * Eigen::Vector3d(arm.cos_angle * cb, arm.cos_angle * sb, -arm.sin_angle);
  return true;
}

InverseKinematics inverse_kinematics(const Geometry& geometry, const Eigen::Vector3d& p_w_m,
                                     const Eigen::Matrix3d& r_wb) {
  InverseKinematics ik;
  for (std::size_t i = 0; i < kLegs; ++i) solve_leg(geometry, i, p_w_m, r_wb, ik);
  return ik;
}

InverseKinematics inverse_kinematics(const Geometry& geometry, const Pose& pose) {
  return inverse_kinematics(geometry, pose.p_w_m, rotation_wb(pose));
}

PerLeg actuator_positions(const Geometry& geometry, const InverseKinematics& ik) {
  return geometry.type == ActuatorType::rotary_servo ? ik.servo_angles_rad : ik.leg_lengths_m;
}

}  // namespace aw::platform
