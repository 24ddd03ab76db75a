// What the platform is allowed to do, frame by frame: the safe-motion sequence of the
// simulator (issue "aeroworks run", item 6; thesis 8.5.5 for PAUSE).
//
//   parked --engage--> engaging --(done)--> running <--pause/resume--> paused
//   running, paused or engaging --input lost for hold_s--> washing out (to neutral, stays)
//   a pause while engaging completes the rise (to the frozen cue), then holds: paused
//   any --park (SIGINT, SIGTERM, fault, end of run)--> parking --(done)--> parked
//
// A transition over T from pose A, moving at v0, to a target B (at rest, or the moving
// cue it blends into) follows
//     P(t) = (1 - s(u)) (A + v0 g(t)) + s(u) B,   u = t / T,
//     s(u) = 3u^2 - 2u^3,   g(t) = t (1 - u)^k,   k = brake_power,
// so the pose and its velocity are continuous at both ends: the platform neither jumps nor
// stops dead when a park or a wash-out begins while it moves, and arrives at the target's
// own velocity. The brake term g starts at v0 and eases it to zero: on its own it
// decelerates at 2 k v0 / T at first and carries the pose at most T/(k+1) (k/(k+1))^k v0
// (0.0567 T v0) beyond the smooth-step's path from A to B. A and v0 are the pose the
// platform was commanded last, after the limits (commanded()), and its velocity over the
// last frame: not the request, which the limiter may have held back or turned around at
// the edge of the workspace. Where the platform is restarted (restart_from) it is taken at
// rest, as the limiter takes it.
//
// A pause holds the platform (thesis 8.5.5) where a brake from its velocity brings it to
// rest over pause_s: P(t) = A + v0 T (1 - (1 - u)^3) / 3, which decelerates at 2 v0 / T at
// first and stops v0 T / 3 past A. The washout is frozen at A meanwhile, so the resume
// blends from the hold back into the cue over pause_s (a pause that came at rest holds at
// A exactly, and its resume follows the cue at once). The supervisor works in
// platform poses relative to neutral and leaves limits and inverse kinematics to the platform
// library, which still clamps whatever comes out of here.
#pragma once

#include <Eigen/Core>
#include <string>

#include "platform/pose.hpp"

namespace aw::apps {

enum class MotionState { parked, engaging, running, paused, washing_out, parking };

const char* to_string(MotionState state);

struct MotionTiming {
  double engage_s = 3.0;   // park -> neutral
  double park_s = 3.0;     // current pose -> park
  double washout_s = 2.0;  // current pose -> neutral after an input is lost
  double pause_s = 0.5;    // a pause's brake to rest, and its resume's blend into the cue
};

// The exponent k of the brake term g(t) = t (1 - t/T)^k above.
inline constexpr int brake_power = 6;

class MotionSupervisor {
 public:
  // park_pose: the resting pose relative to neutral (e.g. fully lowered).
  MotionSupervisor(platform::Pose park_pose, MotionTiming timing);

  void engage();          // from parked: rise to neutral, then follow the cue
  void park();            // from any state: go to the park pose
  void pause();           // hold the current pose (running; engaging: once risen)
  void resume();          // continue from the held pose without a jump
  void input_lost();      // the cue source is gone: wash out to neutral
  void input_restored();  // back to following the cue
  // The platform is known to be at `at`, not where the last frames asked (its actuators
  // missed them): what was under way starts again from there. Following the cue becomes a
  // blend into it, a transition starts over (parked: a park from there); a pause holds
  // there, and its resume blends into the cue.
  void restart_from(const platform::Pose& at);

  // One frame: the pose to command, given the cue the washout computed this frame.
  platform::Pose step(const platform::Pose& cue, double dt_s);
  // The head pose the platform was commanded this frame, after the limits: what a
  // transition or a pause's hold starts from, and whose change over dt_s is the velocity
  // it carries. Without it, the supervisor's own last pose stands for it.
  void commanded(const platform::Pose& pose, double dt_s);

  MotionState state() const { return state_; }
  bool parked() const { return state_ == MotionState::parked; }

 private:
  void begin_transition(MotionState next, const platform::Pose& to, double duration_s);
  // The start of the transition under way, with its brake term, at its elapsed time.
  platform::Pose braked_start() const;
  // A pause's hold begins here: braked to rest from `velocity` over pause_s.
  void begin_hold(const Eigen::Matrix<double, 6, 1>& velocity);

  platform::Pose park_pose_;
  MotionTiming timing_;
  MotionState state_ = MotionState::parked;
  platform::Pose last_;  // last pose commanded (after the limits, where commanded() says)
  // Its velocity over the last frame: x, y, z [m/s], roll, pitch, yaw [rad/s].
  Eigen::Matrix<double, 6, 1> velocity_ = Eigen::Matrix<double, 6, 1>::Zero();
  platform::Pose commanded_;  // the last pose commanded() gave
  platform::Pose from_, to_;
  Eigen::Matrix<double, 6, 1> from_velocity_ = Eigen::Matrix<double, 6, 1>::Zero();
  double elapsed_s_ = 0.0, duration_s_ = 0.0;
  bool blend_into_cue_ = false;   // engaging / resuming: the target is the moving cue
  bool pause_pending_ = false;    // paused while engaging
  bool blend_on_resume_ = false;  // restarted while paused: the resume blends into the cue
  // A pause's brake: from where and how fast it began, and how long it has run.
  platform::Pose hold_from_;
  Eigen::Matrix<double, 6, 1> hold_velocity_ = Eigen::Matrix<double, 6, 1>::Zero();
  double hold_elapsed_s_ = 0.0;
};

}  // namespace aw::apps
