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
//     the position limits are braked for like a target at rest (the stopping speed of
//     the distance left to each), so the final clamp into them never cuts a step short;
//  3. when rate limiting changed anything the commanded pose is recovered by forward
//     kinematics from the last pose; it must be feasible and its own IK must give back
//     the commanded actuators. Whether limited or not, the pose the actuators would come
//     to rest in, braking as hard as they may from the next frame on, must be feasible
//     too (forward kinematics again, only when they move by more than a dt^2 a frame, so
//     a platform at rest or moving slowly pays nothing for it). Otherwise every
//     actuator brakes as hard as it may now, whose rest pose is the last frame's, already
//     found feasible: the acceleration bound holds at the edge of the workspace as well.
//     Only if that braking command's own pose is not feasible (the workspace is not
//     convex) is the last command held, stopping the actuators in one frame; such holds
//     are counted (abrupt_stops). Every command is thus the IK of a feasible pose, within
//     position limits, and never faster than max_speed.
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
  // Holds of moving actuators: the only commands that break the acceleration bound (no
  // feasible braking command was found, or a frame came with no usable dt).
  std::int64_t abrupt_stops = 0;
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
