#include "platform/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aw::platform {

bool is_finite(const Pose& pose) {
  return pose.p_w_m.allFinite() && std::isfinite(pose.roll_rad) && std::isfinite(pose.pitch_rad) &&
         std::isfinite(pose.yaw_rad);
}

namespace {

// Leg i of an IK solution inside its limits (header comment), NaN failing every test.
bool leg_within_limits(const Geometry& geometry, const InverseKinematics& ik, std::size_t i) {
  // The leg, or the servo's rod, rises from its lower end to the platform (W is z down).
  if (!((ik.platform_w_m[i] - ik.rod_base_w_m[i]).z() < 0.0)) return false;
  if (geometry.type != ActuatorType::rotary_servo) {
    const double l = ik.leg_lengths_m[i];
    return l >= geometry.linear.min_length_m && l <= geometry.linear.max_length_m;
  }
  const RotaryServos& sv = geometry.servos;
  const double alpha = ik.servo_angles_rad[i];
  if (!(alpha >= sv.min_angle_rad && alpha <= sv.max_angle_rad)) return false;
  // Transmission: the rod's unit vector along the direction the arm tip moves,
  // t = dH/dalpha / a = (e_z cos(beta), e_z sin(beta), -(e_x cos(beta) + e_y sin(beta)))
  // with e = (H - B) / a (geometry.hpp); |A - H| = s, so no square root is needed.
  const double cb = sv.arm_plane_cos[i], sb = sv.arm_plane_sin[i];
  const Eigen::Vector3d e = (ik.rod_base_w_m[i] - geometry.base_w_m[i]) / sv.arm_length_m;
  const Eigen::Vector3d t(e.z() * cb, e.z() * sb, -(e.x() * cb + e.y() * sb));
  const double transmission = (ik.platform_w_m[i] - ik.rod_base_w_m[i]).dot(t) / sv.rod_length_m;
  return transmission >= kMinServoTransmission;
}

}  // namespace

bool within_limits(const Geometry& geometry, const InverseKinematics& ik) {
  for (std::size_t i = 0; i < kLegs; ++i) {
    if (!leg_within_limits(geometry, ik, i)) return false;
  }
  return true;
}

bool actuators_feasible(const Geometry& geometry, const Pose& pose, InverseKinematics& ik) {
  if (!is_finite(pose)) return false;
  const Eigen::Matrix3d r = rotation_wb(pose);
  for (std::size_t i = 0; i < kLegs; ++i) {
    if (!solve_leg(geometry, i, pose.p_w_m, r, ik) || !leg_within_limits(geometry, ik, i)) {
      return false;
    }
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

bool is_feasible(const Geometry& geometry, const Pose& pose, InverseKinematics& ik) {
  if (!actuators_feasible(geometry, pose, ik)) return false;
  return !conditioning(geometry, kinematic_jacobian(geometry, ik, pose.p_w_m)).near_singular;
}

bool is_feasible(const Geometry& geometry, const Pose& pose) {
  InverseKinematics ik;
  return is_feasible(geometry, pose, ik);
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

// Two turns: angles up to this far name an attitude in other words (360 deg of roll, or
// 180 deg of roll, pitch and yaw at once, are the neutral attitude); beyond, an angle is
// no attitude anyone meant.
constexpr double max_turns_rad = 4.0 * std::numbers::pi;

bool beyond_two_turns(const Pose& p) {
  return std::max({std::abs(p.roll_rad), std::abs(p.pitch_rad), std::abs(p.yaw_rad)}) >
         max_turns_rad;
}

Pose clamp_to_box(const Geometry& geometry, const Pose& request) {
  const double bound = reach_bound_m(geometry);
  const Eigen::Vector3d centre = neutral_pose(geometry).p_w_m;
  Pose p;
  for (Eigen::Index k = 0; k < 3; ++k) {
    p.p_w_m[k] = std::clamp(request.p_w_m[k], centre[k] - bound, centre[k] + bound);
  }
  constexpr double pi = std::numbers::pi;
  p.roll_rad = request.roll_rad;
  p.pitch_rad = request.pitch_rad;
  p.yaw_rad = request.yaw_rad;
  if (beyond_two_turns(request)) {
    // No attitude anyone meant: cut at the ends of the ranges, and flagged.
    p.roll_rad = std::clamp(p.roll_rad, -pi, pi);
    p.pitch_rad = std::clamp(p.pitch_rad, -0.5 * pi, 0.5 * pi);
    p.yaw_rad = std::clamp(p.yaw_rad, -pi, pi);
  } else if (std::abs(p.roll_rad) > pi || std::abs(p.pitch_rad) > 0.5 * pi ||
             std::abs(p.yaw_rad) > pi) {
    // Angles past roll, yaw in [-pi, pi] and pitch in [-pi/2, pi/2] name a rotation those
    // ranges also name (a roll of 360 deg is none): the request is that rotation, its
    // angles read back from the matrix.
    const Eigen::Matrix3d r = rotation_wb(request);
    p.pitch_rad = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    p.roll_rad = std::atan2(r(2, 1), r(2, 2));
    p.yaw_rad = std::atan2(r(1, 0), r(0, 0));
  }
  return p;
}

}  // namespace

namespace {

// Conditioning margin kappa_max - kappa at a pose; negative when not actuator-feasible.
double conditioning_margin(const Geometry& geometry, const Pose& pose) {
  InverseKinematics ik;
  if (!actuators_feasible(geometry, pose, ik)) return -geometry.max_condition_number;
  const double kappa =
      conditioning(geometry, kinematic_jacobian(geometry, ik, pose.p_w_m)).condition_number;
  return std::isfinite(kappa) ? geometry.max_condition_number - kappa
                              : -geometry.max_condition_number;
}

// The second pass: the largest t in [0, hi] with kappa <= kappa_max, for a line whose
// start is well conditioned and whose end hi is not. kappa is smooth along the line, so
// regula falsi (Illinois variant) brackets the crossing in a few steps; a step whose
// pose fails the actuator limits halves the bracket instead, and the bracket is never
// narrowed more than max_steps times, as in plain bisection.
// Returns -1 when the start itself fails.
double condition_boundary(const Geometry& geometry, const Pose& start, const Pose& target,
                          double hi, double f_hi, int max_steps) {
  double lo = 0.0;
  double f_lo = conditioning_margin(geometry, start);
  if (!(f_lo >= 0.0)) return -1.0;
  const double resolution = hi / std::ldexp(1.0, max_steps);
  int side = 0;  // which end moved last, for the Illinois halving
  for (int k = 0; k < max_steps && hi - lo > resolution; ++k) {
    double mid = f_hi < 0.0 && f_hi > -geometry.max_condition_number
                     ? lo + (hi - lo) * f_lo / (f_lo - f_hi)
                     : 0.5 * (lo + hi);
    // Keep each step inside the bracket's middle 98 %, so the bracket always shrinks.
    mid = std::clamp(mid, lo + 0.01 * (hi - lo), hi - 0.01 * (hi - lo));
    const double f = conditioning_margin(geometry, interpolate(start, target, mid));
    if (f >= 0.0) {
      lo = mid;
      f_lo = f;
      if (side == +1) f_hi *= 0.5;
      side = +1;
      if (f < 1e-4 * geometry.max_condition_number) break;  // on the boundary
    } else {
      hi = mid;
      f_hi = f;
      if (side == -1) f_lo *= 0.5;
      side = -1;
    }
  }
  return lo;
}

PullBack pull_back_from(const Geometry& geometry, const Pose& start, const Pose& request,
                        bool start_checked) {
  // A pose found on the rarer paths below, with its IK.
  const auto limited_to = [&](const Pose& p) {
    return PullBack{p, inverse_kinematics(geometry, p), true};
  };
  if (!is_finite(request)) {
    if (start_checked || is_feasible(geometry, start)) return limited_to(start);
    return limited_to(neutral_pose(geometry));
  }
  const Pose target = clamp_to_box(geometry, request);
  // The same rotation under other angles is not a limit: a moved centre, or angles cut, is.
  const bool clamped = target.p_w_m != request.p_w_m || beyond_two_turns(request);
  // The common case: the request is feasible, and the IK that showed it is the answer's.
  PullBack as_asked{target, {}, false};
  if (!clamped && is_feasible(geometry, target, as_asked.ik)) return as_asked;

  const double lc = geometry.characteristic_length_m;
  const double distance =
      (target.p_w_m - start.p_w_m).norm() + lc * (std::abs(target.roll_rad - start.roll_rad) +
                                                  std::abs(target.pitch_rad - start.pitch_rad) +
                                                  std::abs(target.yaw_rad - start.yaw_rad));
  const int steps = std::clamp(
      static_cast<int>(std::ceil(std::log2(distance / kPullBackResolution_m + 1.0))), 1, 60);
  // Feasible at lo, infeasible (or unknown) at hi; halve until hi - lo is one resolution.
  auto bisect = [&](double lo, double hi, auto&& feasible) {
    for (int k = 0; k < steps; ++k) {
      const double mid = 0.5 * (lo + hi);
      (feasible(interpolate(start, target, mid)) ? lo : hi) = mid;
    }
    return lo;
  };
  // First to the actuator limits, which is cheap and almost always the binding bound;
  // only if the Jacobian is ill conditioned there, again with the full test.
  InverseKinematics ik;
  const double t_limits =
      bisect(0.0, 1.0, [&](const Pose& p) { return actuators_feasible(geometry, p, ik); });
  const Pose at_limits = interpolate(start, target, t_limits);
  const double f_limits = conditioning_margin(geometry, at_limits);
  if (f_limits >= 0.0) return limited_to(at_limits);
  // Every pose the second pass keeps has passed the full test (margin >= 0).
  const double t = condition_boundary(geometry, start, target, t_limits, f_limits, steps);
  if (t >= 0.0) return limited_to(interpolate(start, target, t));
  // Only when the start itself was not feasible: start again from neutral.
  if (start_checked) return limited_to(start);
  return pull_back_from(geometry, neutral_pose(geometry), request, true);
}

}  // namespace

PullBack pull_back(const Geometry& geometry, const Pose& last_feasible, const Pose& request) {
  return pull_back_from(geometry, last_feasible, request, false);
}

}  // namespace aw::platform
