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
    const double stop_speed = std::sqrt(2.0 * limits.max_acceleration[i] * std::abs(error));
    const double cap = std::min(limits.max_speed[i], stop_speed);
    double vi = std::clamp(wanted, -cap, cap);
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
