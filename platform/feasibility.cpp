#include "platform/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aw::platform {

bool is_finite(const Pose& pose) {
  return pose.p_w_m.allFinite() && std::isfinite(pose.roll_rad) && std::isfinite(pose.pitch_rad) &&
         std::isfinite(pose.yaw_rad);
}

bool within_limits(const Geometry& geometry, const InverseKinematics& ik) {
  if (geometry.type == ActuatorType::rotary_servo) {
    const RotaryServos& sv = geometry.servos;
    for (std::size_t i = 0; i < kLegs; ++i) {
      const double alpha = ik.servo_angles_rad[i];
      // Written so that NaN fails.
      if (!(alpha >= sv.min_angle_rad && alpha <= sv.max_angle_rad)) return false;
      // Transmission: the rod's unit vector along the direction the arm tip moves,
      // t = dH/dalpha / a, with |A - H| = s so no square root is needed.
      const double beta = sv.arm_plane_angle_rad[i];
      const double sa = std::sin(alpha);
      const Eigen::Vector3d t(-sa * std::cos(beta), -sa * std::sin(beta), -std::cos(alpha));
      const double transmission =
          (ik.platform_w_m[i] - ik.rod_base_w_m[i]).dot(t) / sv.rod_length_m;
      if (!(transmission >= kMinServoTransmission)) return false;
    }
    return true;
  }
  const LinearActuators& la = geometry.linear;
  for (double l : ik.leg_lengths_m) {
    if (!(l >= la.min_length_m && l <= la.max_length_m)) return false;
  }
  return true;
}

Feasibility assess(const Geometry& geometry, const Pose& pose) {
  Feasibility f;
  f.finite = is_finite(pose);
  if (!f.finite) return f;
  f.ik = inverse_kinematics(geometry, pose);
  f.reachable = f.ik.reachable;
  f.within_limits = within_limits(geometry, f.ik);
  if (f.reachable) {
    f.conditioning = conditioning(geometry, kinematic_jacobian(geometry, f.ik, pose.p_w_m));
    f.well_conditioned = !f.conditioning.near_singular;
  }
  return f;
}

bool is_feasible(const Geometry& geometry, const Pose& pose) {
  if (!is_finite(pose)) return false;
  const InverseKinematics ik = inverse_kinematics(geometry, pose);
  if (!ik.reachable || !within_limits(geometry, ik)) return false;
  return !conditioning(geometry, kinematic_jacobian(geometry, ik, pose.p_w_m)).near_singular;
}

double reach_bound_m(const Geometry& geometry) {
  // No upper joint can be further from its base joint than the longest leg (or arm plus
  // rod), so no centre can be further from neutral than that plus the joint radii.
  const double reach = geometry.type == ActuatorType::rotary_servo
                           ? geometry.servos.arm_length_m + geometry.servos.rod_length_m
                           : geometry.linear.max_length_m;
  double radii = 0.0;
  for (std::size_t i = 0; i < kLegs; ++i) {
    radii = std::max(radii, geometry.base_w_m[i].norm() + geometry.platform_b_m[i].norm());
  }
  return reach + radii + geometry.neutral_height_m;
}

Pose interpolate(const Pose& from, const Pose& to, double t) {
  Pose p;
  p.p_w_m = from.p_w_m + t * (to.p_w_m - from.p_w_m);
  p.roll_rad = from.roll_rad + t * (to.roll_rad - from.roll_rad);
  p.pitch_rad = from.pitch_rad + t * (to.pitch_rad - from.pitch_rad);
  p.yaw_rad = from.yaw_rad + t * (to.yaw_rad - from.yaw_rad);
  return p;
}

namespace {

Pose clamp_to_box(const Geometry& geometry, const Pose& request) {
  const double bound = reach_bound_m(geometry);
  const Eigen::Vector3d centre = neutral_pose(geometry).p_w_m;
  Pose p;
  for (Eigen::Index k = 0; k < 3; ++k) {
    p.p_w_m[k] = std::clamp(request.p_w_m[k], centre[k] - bound, centre[k] + bound);
  }
  constexpr double pi = std::numbers::pi;
  p.roll_rad = std::clamp(request.roll_rad, -pi, pi);
  p.pitch_rad = std::clamp(request.pitch_rad, -0.5 * pi, 0.5 * pi);
  p.yaw_rad = std::clamp(request.yaw_rad, -pi, pi);
  return p;
}

}  // namespace

PullBack pull_back(const Geometry& geometry, const Pose& last_feasible, const Pose& request) {
  const Pose start = is_feasible(geometry, last_feasible) ? last_feasible : neutral_pose(geometry);
  if (!is_finite(request)) return {start, true};
  const Pose target = clamp_to_box(geometry, request);
  const bool clamped = target.p_w_m != request.p_w_m || target.roll_rad != request.roll_rad ||
                       target.pitch_rad != request.pitch_rad || target.yaw_rad != request.yaw_rad;
  if (!clamped && is_feasible(geometry, target)) return {target, false};

  const double lc = geometry.characteristic_length_m;
  const double distance =
      (target.p_w_m - start.p_w_m).norm() + lc * (std::abs(target.roll_rad - start.roll_rad) +
                                                  std::abs(target.pitch_rad - start.pitch_rad) +
                                                  std::abs(target.yaw_rad - start.yaw_rad));
  // Feasible at lo, infeasible (or unknown) at hi; halve until hi - lo is one resolution.
  const int steps = std::clamp(
      static_cast<int>(std::ceil(std::log2(distance / kPullBackResolution_m + 1.0))), 1, 60);
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < steps; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (is_feasible(geometry, interpolate(start, target, mid))) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return {interpolate(start, target, lo), true};
}

}  // namespace aw::platform
