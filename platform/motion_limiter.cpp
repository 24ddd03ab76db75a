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

// The pose of actuator positions q by forward kinematics from a nearby pose, when it is
// feasible and its own IK (kept in ik) gives back q (FK found the intended assembly).
bool pose_of(const Geometry& geometry, const PerLeg& q, const Pose& near, Pose& pose,
             InverseKinematics& ik) {
  const ForwardKinematics fk = forward_kinematics(geometry, q, near, {12, 1e-12});
  if (!fk.ok() || !is_feasible(geometry, fk.pose, ik)) return false;
  const PerLeg positions = actuator_positions(geometry, ik);
  for (std::size_t i = 0; i < kLegs; ++i) {
    if (!(std::abs(positions[i] - q[i]) <= 1e-9)) return false;
  }
  pose = fk.pose;
  return true;
}

// Whether the actuators at q, moving at v, come to rest in a feasible pose if each brakes
// by its a dt a frame from the next frame on. From v = u a dt they cover
// a dt^2 (m u - m (m + 1) / 2), m = floor(u), after this frame (stopping_speed's D less
// this frame's step).
bool comes_to_rest_feasibly(const Geometry& geometry, const ActuatorLimits& limits, const PerLeg& q,
                            const PerLeg& v, double dt, const Pose& pose) {
  PerLeg rest = q;
  bool moving = false;
  for (std::size_t i = 0; i < kLegs; ++i) {
    const double step = limits.max_acceleration[i] * dt * dt;
    const double u = std::abs(v[i]) * dt / step;
    const double m = std::floor(u);
    if (m < 1.0) continue;  // at rest after the next frame's step, which is under a dt^2
    moving = true;
    const double d = step * (m * u - 0.5 * m * (m + 1.0));
    rest[i] = std::clamp(q[i] + std::copysign(d, v[i]), limits.min[i], limits.max[i]);
  }
  if (!moving) return true;
  Pose rest_pose;
  InverseKinematics ik;
  return pose_of(geometry, rest, pose, rest_pose, ik);
}

}  // namespace

LimitedCommand limit_motion(const Geometry& geometry, const ActuatorLimits& limits,
                            MotionLimiterState& state, const Pose& request, double dt_s) {
  ++state.frames;
  if (!std::isfinite(dt_s) || !(dt_s > 0.0)) {
    ++state.rejected_frames;
    ++state.limited_frames;
    // With no frame time to brake in, a moving actuator is stopped where it is.
    if (std::any_of(state.velocities.begin(), state.velocities.end(),
                    [](double v) { return v != 0.0; })) {
      ++state.abrupt_stops;
    }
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
    // The position limits are stopped at like a target at rest: never faster towards one
    // than the actuator could still stop from within the distance left. Held every frame,
    // the bound asks for at most max_acceleration: braking by a dt from the stopping speed
    // of d leaves exactly the stopping speed of what remains of d (see stopping_speed).
    vi = std::min(vi, stopping_speed(limits.max_acceleration[i], dt,
                                     std::max(limits.max[i] - state.positions[i], 0.0)));
    vi = std::max(vi, -stopping_speed(limits.max_acceleration[i], dt,
                                      std::max(state.positions[i] - limits.min[i], 0.0)));
    double qi = state.positions[i] + vi * dt;
    qi = std::clamp(qi, limits.min[i], limits.max[i]);
    q[i] = qi;
    v[i] = (qi - state.positions[i]) / dt;
    // Reaching the target exactly is the unlimited case; anything else was limited.
    if (std::abs(qi - target[i]) > 1e-12) rate_limited = true;
  }
  state.targets = target;

  // 3. The pose that the limited actuators produce, if it is feasible and so is the pose
  //    they would come to rest in, braking as hard as they may from here. Otherwise every
  //    actuator brakes as hard as it may now: that rest pose is the last frame's, found
  //    feasible then, so the acceleration bound holds at the edge of the workspace too.
  //    If even that command's pose is not feasible the last command is held.
  LimitedCommand c;
  c.pose = pulled.pose;
  c.ik = pulled.ik;
  if (!rate_limited) q = target;
  bool ok = !rate_limited || pose_of(geometry, q, state.pose, c.pose, c.ik);
  ok = ok && comes_to_rest_feasibly(geometry, limits, q, v, dt, c.pose);
  if (!ok) {
    rate_limited = true;
    for (std::size_t i = 0; i < kLegs; ++i) {
      const double dv = limits.max_acceleration[i] * dt;
      const double vi = state.velocities[i] - std::clamp(state.velocities[i], -dv, dv);
      q[i] = std::clamp(state.positions[i] + vi * dt, limits.min[i], limits.max[i]);
      v[i] = (q[i] - state.positions[i]) / dt;
    }
    ok = pose_of(geometry, q, state.pose, c.pose, c.ik);
  }
  if (!ok) {
    ++state.limited_frames;
    ++state.rate_limited_frames;
    for (std::size_t i = 0; i < kLegs; ++i) {
      if (std::abs(state.velocities[i]) > limits.max_acceleration[i] * dt * (1.0 + 1e-9)) {
        ++state.abrupt_stops;
        break;
      }
    }
    LimitedCommand held = hold(geometry, state);
    held.pose_limited = pulled.limited;
    held.rate_limited = true;
    held.out_of_range = state.time_s < state.out_of_range_until_s;
    return held;
  }
  if (rate_limited) ++state.rate_limited_frames;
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
