#include "apps/motion_supervisor.hpp"

#include <algorithm>

namespace aw::apps {
namespace {

using Vector6d = MotionSupervisor::Rate;

// Slower than this (m/s, rad/s) is at rest for a pause's hold.
constexpr double still_speed = 1e-6;

// The quintic smooth-step: its first and second derivatives vanish at both ends, so a
// move neither starts nor ends with a step of acceleration.
double smooth_step(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

Vector6d as_vector(const platform::Pose& p) {
  Vector6d v;
  v << p.p_w_m, p.roll_rad, p.pitch_rad, p.yaw_rad;
  return v;
}

platform::Pose as_pose(const Vector6d& v) {
  platform::Pose p;
  p.p_w_m = v.head<3>();
  p.roll_rad = v[3];
  p.pitch_rad = v[4];
  p.yaw_rad = v[5];
  return p;
}

}  // namespace

const char* to_string(MotionState state) {
  switch (state) {
    case MotionState::parked: return "parked";
    case MotionState::engaging: return "engaging";
    case MotionState::running: return "running";
    case MotionState::paused: return "paused";
    case MotionState::washing_out: return "washing out";
    case MotionState::parking: return "parking";
  }
  return "?";
}

MotionSupervisor::MotionSupervisor(platform::Pose park_pose, MotionTiming timing)
    : park_pose_(park_pose), timing_(timing), last_(park_pose), commanded_(park_pose) {}

void MotionSupervisor::begin_transition(MotionState next, const platform::Pose& to,
                                        double duration_s) {
  state_ = next;
  from_ = last_;
  from_velocity_ = velocity_;
  to_ = to;
  target_start_ = to;
  target_velocity_.setZero();
  blend_into_cue_ = false;
  power_ = brake_power;
  // Out of the lower half towards the park pose, heave first; into the park pose, last.
  heave_order_ = next == MotionState::parking ? HeaveOrder::last
                 : from_.p_w_m.z() >= 0.5 * park_pose_.p_w_m.z() && park_pose_.p_w_m.z() > 0.0
                     ? HeaveOrder::first
                     : HeaveOrder::with_the_rest;
  elapsed_s_ = 0.0;
  duration_s_ = std::max(duration_s, 1e-9);
}

void MotionSupervisor::begin_blend(double duration_s, const Vector6d& cue_velocity) {
  begin_transition(MotionState::engaging, platform::Pose{}, duration_s);
  blend_into_cue_ = true;
  power_ = blend_brake_power;
  target_start_ = cue_;
  target_velocity_ = cue_velocity;
  // No cue seen yet (an engage before the first frame): the first frame's cue anchors it.
  anchor_on_first_step_ = !cue_seen_;
}

void MotionSupervisor::engage() {
  if (state_ != MotionState::parked) return;
  begin_blend(timing_.engage_s, cue_velocity_);
}

void MotionSupervisor::park() {
  if (state_ == MotionState::parked || state_ == MotionState::parking) return;
  begin_transition(MotionState::parking, park_pose_, timing_.park_s);
  blend_on_resume_ = false;
}

void MotionSupervisor::begin_hold(const Vector6d& velocity) {
  hold_from_ = last_;
  // Under a micrometre (microradian) a second is at rest: the hold is where the pause came.
  hold_velocity_ = velocity.lpNorm<Eigen::Infinity>() > still_speed ? velocity : Vector6d::Zero();
  hold_elapsed_s_ = 0.0;
}

void MotionSupervisor::pause() {
  if (state_ != MotionState::running && state_ != MotionState::engaging) return;
  // A rise or a blend under way stops where its brake brings it; the resume finishes it.
  resume_blend_s_ = state_ == MotionState::engaging ? timing_.engage_s : timing_.pause_s;
  blend_on_resume_ = state_ == MotionState::engaging;
  // The washout freezes with the aircraft and, resumed, goes on at the cue's velocity now.
  paused_cue_velocity_ = cue_velocity_;
  state_ = MotionState::paused;
  begin_hold(velocity_);
}

void MotionSupervisor::resume() {
  if (state_ != MotionState::paused) return;
  state_ = MotionState::running;
  const bool cue_moves = paused_cue_velocity_.lpNorm<Eigen::Infinity>() > still_speed;
  // A hold that came at rest on a cue at rest is the cue: following it again is continuous.
  // Otherwise (braked past the frozen cue, a cue that goes on moving, an unfinished rise or
  // a restart elsewhere) blend from the hold into the cue.
  if (blend_on_resume_ || !hold_velocity_.isZero() || cue_moves) {
    begin_blend(resume_blend_s_, paused_cue_velocity_);
  }
  blend_on_resume_ = false;
}

void MotionSupervisor::input_lost() {
  // Engaging follows the cue as well (the first rise, or the blend back after an input
  // returned): a loss then washes out from wherever the blend has reached.
  if (state_ == MotionState::running || state_ == MotionState::paused ||
      state_ == MotionState::engaging) {
    begin_transition(MotionState::washing_out, platform::Pose{}, timing_.washout_s);
    blend_on_resume_ = false;
  }
}

void MotionSupervisor::input_restored() {
  // Blend from where the platform is back into the live cue.
  if (state_ == MotionState::washing_out) begin_blend(timing_.engage_s, cue_velocity_);
}

void MotionSupervisor::restart_from(const platform::Pose& at) {
  last_ = at;
  commanded_ = at;
  velocity_.setZero();  // where the actuators stopped; how they move is not known
  switch (state_) {
    case MotionState::parked:
      begin_transition(MotionState::parking, park_pose_, timing_.park_s);
      break;
    case MotionState::paused:  // held where the platform is; the resume blends from there
      blend_on_resume_ = true;
      resume_blend_s_ = timing_.engage_s;
      begin_hold(Vector6d::Zero());
      break;
    case MotionState::running:
    case MotionState::engaging: begin_blend(timing_.engage_s, cue_velocity_); break;
    case MotionState::washing_out:
      begin_transition(MotionState::washing_out, platform::Pose{}, timing_.washout_s);
      break;
    case MotionState::parking: begin_transition(MotionState::parking, park_pose_, timing_.park_s);
  }
}

platform::Pose MotionSupervisor::step(const platform::Pose& cue, double dt_s) {
  const platform::Pose before = last_;
  if (dt_s > 0.0 && as_vector(cue).allFinite()) {
    cue_velocity_ =
        cue_seen_ ? Vector6d((as_vector(cue) - as_vector(cue_)) / dt_s) : Vector6d::Zero();
    cue_ = cue;
    cue_seen_ = true;
  } else {
    cue_velocity_.setZero();
  }
  if (anchor_on_first_step_ && blend_into_cue_ && cue_seen_) {
    target_start_ = cue_;
    target_velocity_.setZero();
    anchor_on_first_step_ = false;
  }
  switch (state_) {
    case MotionState::parked: last_ = park_pose_; break;
    case MotionState::paused: {  // brake to the hold, then hold: a fixed pose once at rest
      hold_elapsed_s_ = std::min(hold_elapsed_s_ + dt_s, timing_.pause_s);
      const double u = timing_.pause_s > 0.0 ? hold_elapsed_s_ / timing_.pause_s : 1.0;
      const double rest = 1.0 - u;
      last_ = as_pose(as_vector(hold_from_) +
                      hold_velocity_ * (timing_.pause_s * (1.0 - rest * rest * rest) / 3.0));
      break;
    }
    case MotionState::running: last_ = cue; break;
    case MotionState::engaging:
    case MotionState::washing_out:
    case MotionState::parking: {
      elapsed_s_ += dt_s;
      const double u = std::clamp(elapsed_s_ / duration_s_, 0.0, 1.0);
      double ease = 1.0;  // (1 - u)^k
      for (int i = 0; i < power_; ++i) ease *= 1.0 - u;
      // The target, and the offset from it that fades: where the move began and how much
      // faster than the target it moved, braked by g; less the target's departure from
      // the straight line it was on when the move began (zero for a target at rest),
      // which comes in over the first quarter of the move.
      const Vector6d target = as_vector(blend_into_cue_ ? cue : to_);
      const Vector6d offset = as_vector(from_) - as_vector(target_start_) +
                              (from_velocity_ - target_velocity_) * (u * duration_s_ * ease);
      const Vector6d departure =
          target - as_vector(target_start_) - target_velocity_ * (u * duration_s_);
      Vector6d fade = Vector6d::Constant(1.0 - smooth_step(u));
      if (heave_order_ == HeaveOrder::first) fade[2] = 1.0 - smooth_step(2.0 * u);
      if (heave_order_ == HeaveOrder::last) fade[2] = 1.0 - smooth_step(2.0 * u - 1.0);
      const double departure_fade = 1.0 - smooth_step(4.0 * u);
      last_ = as_pose(target + fade.cwiseProduct(offset) - departure_fade * departure);
      if (elapsed_s_ >= duration_s_) {
        if (state_ == MotionState::engaging) state_ = MotionState::running;
        if (state_ == MotionState::parking) state_ = MotionState::parked;
        // washing_out stays at neutral until the input returns or the run parks.
        if (state_ == MotionState::washing_out) {
          from_ = to_;
          from_velocity_.setZero();
          elapsed_s_ = duration_s_;
        }
      }
      break;
    }
  }
  velocity_ =
      dt_s > 0.0 ? Vector6d((as_vector(last_) - as_vector(before)) / dt_s) : Vector6d::Zero();
  // A non-finite cue is the limiter's to refuse; no transition is to inherit it.
  if (!velocity_.allFinite()) velocity_.setZero();
  return last_;
}

void MotionSupervisor::commanded(const platform::Pose& pose, double dt_s) {
  if (!as_vector(pose).allFinite()) return;
  velocity_ = dt_s > 0.0 && as_vector(commanded_).allFinite()
                  ? Vector6d((as_vector(pose) - as_vector(commanded_)) / dt_s)
                  : Vector6d::Zero();
  commanded_ = pose;
  last_ = pose;
}

}  // namespace aw::apps
