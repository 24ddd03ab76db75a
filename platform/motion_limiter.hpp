// Frame-by-frame safety limiting between the washout output and the actuators.
//
// Each frame:
//  1. pose limiting: an infeasible request (feasibility.hpp) is pulled back by bisection
//     along the line from the last commanded (feasible) pose; NaN or infinite requests
//     keep the last pose;
//  2. rate limiting, per actuator (leg length or servo angle q, like a Maestro channel's
//     speed and acceleration settings): the velocity towards the target is capped at
//     max_speed, and its part beyond the target's own speed (the target's change since the
//     last frame, / dt) at the stopping speed, the highest from which the actuator braking
//     by a dt a frame still stops within |q_target - q| (about sqrt(2 a |q_target - q|)):
//     it stops on a target without limiting one it merely follows, at any frame rate; the
//     velocity then may change by at most max_acceleration * dt from the last frame's;
//     positions are finally clamped into the limits, which only ever reduces a step;
//  3. when rate limiting changed anything the commanded pose is recovered by forward
//     kinematics from the last pose; if that fails, is not feasible, or its own IK does
//     not give back the commanded actuators, the last command is held. Every command is thus the IK
//     of a feasible pose, within position limits, and never faster than max_speed.
// The OUT OF RANGE flag (thesis 8.5.5) rises whenever step 1 pulls a request back and
// stays up for 3 s of frame time; counters record how many frames were limited.
// dt is clamped to at most 0.1 s; a non-finite or non-positive dt holds the last command.
// Units: m, rad, s.
#pragma once

#include <cstdint>

#include "platform/geometry.hpp"
#include "platform/inverse_kinematics.hpp"
#include "platform/pose.hpp"

namespace aw::platform {

inline constexpr double kOutOfRangeHold_s = 3.0;  // thesis 8.5.5
inline constexpr double kMaxFrameStep_s = 0.1;

struct MotionLimiterState {
  Pose pose;            // last commanded pose (feasible)
  PerLeg positions{};   // last commanded leg lengths (m) or arm angles (rad)
  PerLeg velocities{};  // per second
  PerLeg targets{};     // last frame's targets (the request's actuators, after step 1)
  double time_s = 0.0;  // sum of the accepted frame steps
  double out_of_range_until_s = -1.0;
  std::int64_t frames = 0;
  std::int64_t limited_frames = 0;       // frames whose command differs from the request
  std::int64_t pose_limited_frames = 0;  // pulled back (infeasible or non-finite request)
  std::int64_t rate_limited_frames = 0;  // speed, acceleration or stopping bound was active
  std::int64_t rejected_frames = 0;      // non-finite request or dt
};

struct LimitedCommand {
  Pose pose;             // feasible
  InverseKinematics ik;  // of pose: positions are its leg lengths or arm angles
  PerLeg positions{};    // what to send: leg lengths (m) or servo arm angles (rad)
  PerLeg velocities{};
  bool pose_limited = false;
  bool rate_limited = false;
  bool out_of_range = false;  // the held OUT OF RANGE indicator
};

// At rest in the neutral pose.
MotionLimiterState initial_limiter_state(const Geometry& geometry);

LimitedCommand limit_motion(const Geometry& geometry, const ActuatorLimits& limits,
                            MotionLimiterState& state, const Pose& request, double dt_s);

}  // namespace aw::platform
