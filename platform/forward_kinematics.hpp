// Forward kinematics (the thesis leaves it out, 3.3): the pose whose inverse kinematics
// gives the measured actuator values, by Newton-Raphson from the previous pose.
//
// Unknowns are the centre p and the rotation R; residuals r_i = |p + R S_i - C_i| - d_i
// with C_i = B_i and d_i the leg lengths (linear actuators), or C_i = H_i(alpha_i), the
// horn tips of the measured servo angles, and every d_i the rod length (rotary servos).
// Each step solves J [dp; dtheta] = -r with the analytic Jacobian (jacobian.hpp), then
// p += dp and R = exp([dtheta]x) R, so the rotation stays orthonormal. From the previous
// frame's pose the iteration converges quadratically: 1e-9 m in at most 6 steps.
// Failure (no convergence, a singular Jacobian, non-finite input) is reported; the pose
// is then the last iterate and must not be used. Units: m, rad.
#pragma once

#include "platform/geometry.hpp"
#include "platform/pose.hpp"

namespace aw::platform {

enum class FkStatus { converged, not_converged, singular, invalid_input };

struct FkOptions {
  int max_iterations = 6;
  double tolerance_m = 1e-12;  // largest leg (rod) length residual accepted
};

struct ForwardKinematics {
  Pose pose;
  int iterations = 0;
  double residual_m = 0.0;  // largest |residual| at the returned pose
  FkStatus status = FkStatus::invalid_input;
  bool ok() const { return status == FkStatus::converged; }
};

// Leg lengths B_i -> A_i (any actuator type).
ForwardKinematics forward_kinematics_from_legs(const Geometry& geometry,
                                               const PerLeg& leg_lengths_m, const Pose& start,
                                               FkOptions options = {});
// Servo arm angles, through the horn tips with every rod length equal.
ForwardKinematics forward_kinematics_from_servos(const Geometry& geometry,
                                                 const PerLeg& servo_angles_rad, const Pose& start,
                                                 FkOptions options = {});
// From actuator_positions(): legs for linear actuators, arm angles for servos.
ForwardKinematics forward_kinematics(const Geometry& geometry, const PerLeg& actuator_positions,
                                     const Pose& start, FkOptions options = {});

// 3-2-1 Euler angles (roll, pitch, yaw) of a rotation matrix, inverse of rotation_wb.
void euler_from_rotation(const Eigen::Matrix3d& r_wb, double& roll_rad, double& pitch_rad,
                         double& yaw_rad);

}  // namespace aw::platform
