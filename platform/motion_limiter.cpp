#include "platform/motion_limiter.hpp"

#include <algorithm>
#include <cmath>

#include "platform/feasibility.hpp"
#include "platform/forward_kinematics.hpp"
#include "platform/inverse_kinematics.hpp"

namespace aw::platform {

MotionLimiterState initial_limiter_state(const Geometry& geometry) {
  MotionLimiterState s;
  s.pose = neutral_pose(geometry);
  s.positions = actuator_positions(geometry, inverse_kinematics(geometry, s.pose));
  s.targets = s.positions;
  return s;
}

namespace {

LimitedCommand hold(const Geometry& geometry, MotionLimiterState& state) {
  state.velocities.fill(0.0);
  LimitedCommand c;
  c.pose = state.pose;
  c.ik = inverse_kinematics(geometry, state.pose);
  c.positions = state.positions;
  c.velocities = state.velocities;
  return c;
}

// The highest speed from which an actuator that moves v dt a frame and slows by at most
// a dt a frame still stops within a distance d. From v = u a dt it covers
// D(u) = a dt^2 ((m + 1) u - m (m + 1) / 2), m = floor(u), before it stands still: D is
// increasing and linear between integers, so it is inverted exactly. As dt -> 0 it tends
// to the continuous sqrt(2 a d), which would overshoot by up to a dt^2 / 8.
double stopping_speed(double a, double dt, double d) {
  const double step = a * dt * dt;
  const double n = d / step;  // the distance in steps
  const double m = std::floor(0.5 * (std::sqrt(1.0 + 8.0 * n) - 1.0));
  return a * dt * (n + 0.5 * m * (m + 1.0)) / (m + 1.0);
}

// The pose's own IK, kept in ik, gives the commanded actuators (FK found the intended
// assembly).
bool reproduces(const Geometry& geometry, const Pose& pose, const PerLeg& q,
                InverseKinematics& ik) {
  ik = inverse_kinematics(geometry, pose);
  const PerLeg positions = actuator_positions(geometry, ik);
  for (std::size_t i = 0; i < kLegs; ++i) {
    if (!(std::abs(positions[i] - q[i]) <= 1e-9)) return false;
  }
  return true;
}

}  // namespace

LimitedCommand limit_motion(const Geometry& geometry, const ActuatorLimits& limits,
                            MotionLimiterState& state, const Pose& request, double dt_s) {
  ++state.frames;
  if (!std::isfinite(dt_s) || !(dt_s > 0.0)) {
    ++state.rejected_frames;
    ++state.limited_frames;
    LimitedCommand c = hold(geometry, state);
    c.rate_limited = true;
    c.out_of_range = state.time_s < state.out_of_range_until_s;
    return c;
  }
  const double dt = std::min(dt_s, kMaxFrameStep_s);
  state.time_s += dt;

  // 1. Pose limiting.
  if (!is_finite(request)) ++state.rejected_frames;
  const PullBack pulled = pull_back(geometry, state.pose, request);
  if (pulled.limited) {
    ++state.pose_limited_frames;
    state.out_of_range_until_s = state.time_s + kOutOfRangeHold_s;
  }
  const PerLeg target = actuator_positions(geometry, pulled.ik);

  // 2. Rate limiting per actuator.
  PerLeg q{}, v{};
  bool rate_limited = false;
  for (std::size_t i = 0; i < kLegs; ++i) {
    const double error = target[i] - state.positions[i];
    const double wanted = error / dt;
    // The stopping bound holds the speed relative to the target, which moves on at its
    // last frame's speed: closing in faster than the stopping speed could not stop on it.
    // Tracking a moving target closes in at zero relative speed, so the bound leaves it
    // alone at any frame rate; on a target at rest it is the plain stopping bound.
    const double target_speed = (target[i] - state.targets[i]) / dt;
    double closing = wanted - target_speed;
    if (closing * error > 0.0) {
      const double stop_speed = stopping_speed(limits.max_acceleration[i], dt, std::abs(error));
      closing = std::clamp(closing, -stop_speed, stop_speed);
    }
    double vi = std::clamp(target_speed + closing, -limits.max_speed[i], limits.max_speed[i]);
    const double dv = limits.max_acceleration[i] * dt;
    vi = std::clamp(vi, state.velocities[i] - dv, state.velocities[i] + dv);
    vi = std::clamp(vi, -limits.max_speed[i], limits.max_speed[i]);
    double qi = state.positions[i] + vi * dt;
    qi = std::clamp(qi, limits.min[i], limits.max[i]);
    q[i] = qi;
    v[i] = (qi - state.positions[i]) / dt;
    // Reaching the target exactly is the unlimited case; anything else was limited.
    if (std::abs(qi - target[i]) > 1e-12) rate_limited = true;
  }
  state.targets = target;

  // 3. The pose that the limited actuators produce.
  LimitedCommand c;
  c.pose = pulled.pose;
  c.ik = pulled.ik;
  if (rate_limited) {
    const ForwardKinematics fk = forward_kinematics(geometry, q, state.pose, {12, 1e-12});
    if (!fk.ok() || !is_feasible(geometry, fk.pose) || !reproduces(geometry, fk.pose, q, c.ik)) {
      ++state.limited_frames;
      ++state.rate_limited_frames;
      LimitedCommand held = hold(geometry, state);
      held.pose_limited = pulled.limited;
      held.rate_limited = true;
      held.out_of_range = state.time_s < state.out_of_range_until_s;
      return held;
    }
    c.pose = fk.pose;
    ++state.rate_limited_frames;
  } else {
    q = target;
  }
  if (rate_limited || pulled.limited) ++state.limited_frames;
  state.pose = c.pose;
  state.positions = q;
  state.velocities = v;
  c.positions = q;
  c.velocities = v;
  c.pose_limited = pulled.limited;
  c.rate_limited = rate_limited;
  c.out_of_range = state.time_s < state.out_of_range_until_s;
  return c;
}

}  // namespace aw::platform
