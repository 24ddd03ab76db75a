#include "platform/forward_kinematics.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

#include "platform/feasibility.hpp"
#include "platform/jacobian.hpp"

namespace aw::platform {

void euler_from_rotation(const Eigen::Matrix3d& r, double& roll_rad, double& pitch_rad,
                         double& yaw_rad) {
  // From thesis eq. 3.7: r20 = -sin(pitch), r21 = cos(pitch) sin(roll), r22 = cos(pitch)
  // cos(roll), r10 = sin(yaw) cos(pitch), r00 = cos(yaw) cos(pitch).
  pitch_rad = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  roll_rad = std::atan2(r(2, 1), r(2, 2));
  yaw_rad = std::atan2(r(1, 0), r(0, 0));
}

namespace {

// Solves |p + R S_i - C_i| = d_i for (p, R).
ForwardKinematics solve(const Geometry& g, const Joints& fixed, const PerLeg& target,
                        const Pose& start, const FkOptions& options) {
  ForwardKinematics fk;
  fk.pose = start;
  if (!is_finite(start)) return fk;
  for (std::size_t i = 0; i < kLegs; ++i) {
    if (!fixed[i].allFinite() || !std::isfinite(target[i]) || !(target[i] > 0.0)) return fk;
  }
  Eigen::Vector3d p = start.p_w_m;
  Eigen::Matrix3d r = rotation_wb(start);
  Joints a{};
  Vector6d residual;
  auto evaluate = [&] {
    double worst = 0.0;
    for (std::size_t i = 0; i < kLegs; ++i) {
      a[i] = p + r * g.platform_b_m[i];
      const double ri = (a[i] - fixed[i]).norm() - target[i];
      residual[static_cast<Eigen::Index>(i)] = ri;
      worst = std::max(worst, std::abs(ri));
    }
    return worst;
  };
  fk.residual_m = evaluate();
  fk.status = FkStatus::not_converged;
  while (fk.residual_m > options.tolerance_m) {
    if (fk.iterations >= options.max_iterations) break;
    const Matrix6d j = distance_jacobian(a, fixed, p);
    const Eigen::PartialPivLU<Matrix6d> lu(j);
    const double det = lu.determinant();
    if (!std::isfinite(det) || std::abs(det) < 1e-14) {
      fk.status = FkStatus::singular;
      break;
    }
    const Vector6d step = lu.solve(-residual);
    if (!step.allFinite()) {
      fk.status = FkStatus::singular;
      break;
    }
    p += step.head<3>();
    const Eigen::Vector3d dtheta = step.tail<3>();
    const double angle = dtheta.norm();
    if (angle > 0.0) r = Eigen::AngleAxisd(angle, dtheta / angle).toRotationMatrix() * r;
    ++fk.iterations;
    fk.residual_m = evaluate();
  }
  fk.pose.p_w_m = p;
  euler_from_rotation(r, fk.pose.roll_rad, fk.pose.pitch_rad, fk.pose.yaw_rad);
  if (fk.status == FkStatus::not_converged && fk.residual_m <= options.tolerance_m) {
    fk.status = FkStatus::converged;
  }
  return fk;
}

}  // namespace

ForwardKinematics forward_kinematics_from_legs(const Geometry& geometry,
                                               const PerLeg& leg_lengths_m, const Pose& start,
                                               FkOptions options) {
  return solve(geometry, geometry.base_w_m, leg_lengths_m, start, options);
}

ForwardKinematics forward_kinematics_from_servos(const Geometry& geometry,
                                                 const PerLeg& servo_angles_rad, const Pose& start,
                                                 FkOptions options) {
  Joints tips{};
  for (std::size_t i = 0; i < kLegs; ++i) {
    tips[i] = horn_tip_w_m(geometry, i, servo_angles_rad[i]);
  }
  PerLeg rods{};
  rods.fill(geometry.servos.rod_length_m);
  return solve(geometry, tips, rods, start, options);
}

ForwardKinematics forward_kinematics(const Geometry& geometry, const PerLeg& actuator_positions,
                                     const Pose& start, FkOptions options) {
  return geometry.type == ActuatorType::rotary_servo
             ? forward_kinematics_from_servos(geometry, actuator_positions, start, options)
             : forward_kinematics_from_legs(geometry, actuator_positions, start, options);
}

}  // namespace aw::platform
