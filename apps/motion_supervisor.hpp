// What the platform is allowed to do, frame by frame: the safe-motion sequence of the
// simulator (issue "aeroworks run", item 6; thesis 8.5.5 for PAUSE).
//
//   parked --engage--> engaging --(done)--> running <--pause/resume--> paused
//   running, paused or engaging --input lost for hold_s--> washing out (to neutral, stays)
//   a pause while engaging brakes the rise to a hold; the resume finishes it
//   any --park (SIGINT, SIGTERM, fault, end of run)--> parking --(done)--> parked
//
// A transition over T from pose A, moving at v0, to a target B(t) (a pose at rest, or the
// moving cue it blends into, B(0) = B0 moving at vB0) follows
//     P(t) = B(t) + (1 - s(u)) (A - B0 + (v0 - vB0) g(t)) - (1 - s(4u)) R(t),
//     R(t) = B(t) - B0 - vB0 t,   u = t / T,   (s(4u) = 1 from u = 1/4 on)
//     s(u) = 10u^3 - 15u^4 + 6u^5,   g(t) = t (1 - u)^k,
//     k = brake_power (blend_brake_power),
// so the pose and its velocity are continuous at both ends: the platform neither jumps nor
// stops dead when a park or a wash-out begins while it moves, and arrives on the target
// at the target's own velocity. s has no acceleration at its ends either (its peak speed
// is 1.875 |A - B0| / T, at u = 1/2), so a move from rest to rest is free of steps of
// acceleration; the brake term's is the one it needs to take up v0 - vB0. R is the
// target's departure from the straight line it was on when the move began (zero for a
// target at rest, or one moving steadily); it comes in over the first quarter of the move,
// so the cue's own acceleration reaches the platform from nothing, not at full weight from
// the first frame (a rise into a cue that accelerates starts from rest). Over the whole
// move instead, the line B0 + vB0 t would stand in for a cue that turns back (a
// washout's), and carry the platform up to 30 % past the cue's own swing. (For a target
// at rest, P = (1 - s)(A + v0 g) + s B.) The brake term g carries the velocity relative
// to the target and eases it to zero: on its own it decelerates at 2 k (v0 - vB0) / T at
// first and carries the pose at most T/(k+1) (k/(k+1))^k |v0 - vB0| (k = 6:
// 0.0567 T |v0 - vB0|; k = 2: 0.148 T |v0 - vB0|) beyond the smooth-step's path; a
// platform that moves with a steadily moving cue it blends into is not slowed at all. A and v0 are
// the pose the platform was commanded last, after the limits (commanded()), and its velocity over
// the last frame: not the request, which the limiter may have held back or turned around at the
// edge of the workspace. Where the platform is restarted (restart_from) it is taken at rest, as the
// limiter takes it.
//
// Heave goes first out of the park pose and last into it. The park pose is low, where the
// platform can hardly tilt or translate; a straight path between it and a tilted pose
// leaves the workspace, and the limits then hold the platform at the edge until the path
// comes back in, and it catches up at full actuator speed. So a move that begins in the
// lower half between neutral and the park pose (the rise from park, a restart there)
// fades heave's offset with s(min(2u, 1)), done at half time, and a park with
// s(max(2u - 1, 0)), begun at half time; the other five axes, and every other move, with
// s(u).
//
// A pause holds the platform (thesis 8.5.5) where a brake from its velocity brings it to
// rest over pause_s: P(t) = A + v0 T (1 - (1 - u)^3) / 3, which decelerates at 2 v0 / T at
// first and stops v0 T / 3 past A, and then holds that pose fixed. The washout is frozen
// meanwhile and, resumed, goes on at the velocity its cue had when the pause came, so the
// resume blends from the hold into the cue over pause_s (over engage_s if the pause cut a
// rise or a blend short). A pause at rest on a cue at rest holds exactly where it came, and
// its resume follows the cue at once. The supervisor works in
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

// The exponent k of the brake term g(t) = t (1 - t/T)^k above: for a move to a pose at
// rest (a park, a wash-out), where it bounds how far the platform carries on; and for a
// blend into the moving cue, where the smooth-step takes the platform onto the cue anyway
// and k = 2 eases the velocity difference over the whole blend (at first 4 dv / T).
inline constexpr int brake_power = 6;
inline constexpr int blend_brake_power = 2;

class MotionSupervisor {
 public:
  // A pose's rate of change: x, y, z [m/s], roll, pitch, yaw [rad/s].
  using Rate = Eigen::Matrix<double, 6, 1>;

  // park_pose: the resting pose relative to neutral (e.g. fully lowered).
  MotionSupervisor(platform::Pose park_pose, MotionTiming timing);

  void engage();          // from parked: rise to neutral, then follow the cue
  void park();            // from any state: go to the park pose
  void pause();           // brake to a hold (running or engaging)
  void resume();          // blend from the hold back into the cue (or follow it at once)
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
  // A transition into the moving cue, from the cue of the last frame moving at cue_velocity.
  void begin_blend(double duration_s, const Rate& cue_velocity);
  // A pause's hold begins here: braked to rest from `velocity` over pause_s.
  void begin_hold(const Rate& velocity);

  platform::Pose park_pose_;
  MotionTiming timing_;
  MotionState state_ = MotionState::parked;
  platform::Pose last_;           // last pose commanded (after the limits, where commanded() says)
  Rate velocity_ = Rate::Zero();  // its velocity over the last frame
  platform::Pose commanded_;      // the last pose commanded() gave
  platform::Pose from_, to_;
  Rate from_velocity_ = Rate::Zero();
  // The target where the transition began, and its velocity then (B0, vB0 above).
  platform::Pose target_start_;
  Rate target_velocity_ = Rate::Zero();
  int power_ = brake_power;  // k of the transition under way
  // Heave's place in the transition under way (see the header comment).
  enum class HeaveOrder { with_the_rest, first, last };
  HeaveOrder heave_order_ = HeaveOrder::with_the_rest;
  // The cue of the last frame, and its velocity over that frame.
  platform::Pose cue_;
  Rate cue_velocity_ = Rate::Zero();
  bool cue_seen_ = false;
  bool anchor_on_first_step_ = false;  // a blend begun before any cue was seen
  Rate paused_cue_velocity_ = Rate::Zero();
  double resume_blend_s_ = 0.0;  // how long the resume's blend into the cue takes
  double elapsed_s_ = 0.0, duration_s_ = 0.0;
  bool blend_into_cue_ = false;   // engaging / resuming: the target is the moving cue
  bool blend_on_resume_ = false;  // the resume must blend (a restart, an unfinished rise)
  // A pause's brake: from where and how fast it began, and how long it has run.
  platform::Pose hold_from_;
  Rate hold_velocity_ = Rate::Zero();
  double hold_elapsed_s_ = 0.0;
};

}  // namespace aw::apps
