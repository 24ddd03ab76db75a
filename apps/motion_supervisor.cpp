#include "apps/motion_supervisor.hpp"

#include "platform/feasibility.hpp"

#include <algorithm>

namespace aw::apps {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// Slower than this (m/s, rad/s) is at rest for a pause's hold.
constexpr double still_speed = 1e-6;

double smooth_step(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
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
  elapsed_s_ = 0.0;
  duration_s_ = std::max(duration_s, 1e-9);
}

void MotionSupervisor::engage() {
  if (state_ != MotionState::parked) return;
  begin_transition(MotionState::engaging, platform::Pose{}, timing_.engage_s);
  blend_into_cue_ = true;
}

void MotionSupervisor::park() {
  if (state_ == MotionState::parked || state_ == MotionState::parking) return;
  begin_transition(MotionState::parking, park_pose_, timing_.park_s);
  blend_into_cue_ = false;
  pause_pending_ = false;
  blend_on_resume_ = false;
}

void MotionSupervisor::begin_hold(const Vector6d& velocity) {
  hold_from_ = last_;
  // Under a micrometre (microradian) a second is at rest: the hold is where the pause came.
  hold_velocity_ = velocity.lpNorm<Eigen::Infinity>() > still_speed ? velocity : Vector6d::Zero();
  hold_elapsed_s_ = 0.0;
}

void MotionSupervisor::pause() {
  if (state_ == MotionState::running) {
    state_ = MotionState::paused;
    begin_hold(velocity_);
  }
  // Rising to a frozen cue is already a hold at its end: the pause takes over there.
  if (state_ == MotionState::engaging) pause_pending_ = true;
}

void MotionSupervisor::resume() {
  if (state_ == MotionState::paused) {
    state_ = MotionState::running;
    if (blend_on_resume_) {
      // Held somewhere else than the cue (restart_from): blend into it over the engage time.
      begin_transition(MotionState::engaging, platform::Pose{}, timing_.engage_s);
      blend_into_cue_ = true;
    } else if (!hold_velocity_.isZero()) {
      // Braked past the frozen cue: back into it, from the brake's state, over pause_s.
      begin_transition(MotionState::engaging, platform::Pose{}, timing_.pause_s);
      blend_into_cue_ = true;
    }
    // Otherwise the hold is the frozen washout's cue: following it again is continuous.
  }
  blend_on_resume_ = false;
  pause_pending_ = false;
}

void MotionSupervisor::input_lost() {
  // Engaging follows the cue as well (the first rise, or the blend back after an input
  // returned): a loss then washes out from wherever the blend has reached.
  if (state_ == MotionState::running || state_ == MotionState::paused ||
      state_ == MotionState::engaging) {
    begin_transition(MotionState::washing_out, platform::Pose{}, timing_.washout_s);
    blend_into_cue_ = false;
    pause_pending_ = false;
  }
}

void MotionSupervisor::input_restored() {
  if (state_ == MotionState::washing_out) {
    // Blend from where the platform is back into the live cue.
    begin_transition(MotionState::engaging, platform::Pose{}, timing_.engage_s);
    blend_into_cue_ = true;
  }
}

platform::Pose MotionSupervisor::braked_start() const {
  const double u = std::clamp(elapsed_s_ / duration_s_, 0.0, 1.0);
  double ease = 1.0;  // (1 - u)^k
  for (int i = 0; i < brake_power; ++i) ease *= 1.0 - u;
  return as_pose(as_vector(from_) + from_velocity_ * (u * duration_s_ * ease));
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
      begin_hold(Vector6d::Zero());
      break;
    case MotionState::running:
    case MotionState::engaging:
      begin_transition(MotionState::engaging, platform::Pose{}, timing_.engage_s);
      blend_into_cue_ = true;
      break;
    case MotionState::washing_out:
      begin_transition(MotionState::washing_out, platform::Pose{}, timing_.washout_s);
      break;
    case MotionState::parking: begin_transition(MotionState::parking, park_pose_, timing_.park_s);
  }
}

platform::Pose MotionSupervisor::step(const platform::Pose& cue, double dt_s) {
  const platform::Pose before = last_;
  switch (state_) {
    case MotionState::parked: last_ = park_pose_; break;
    case MotionState::paused: {  // brake to the hold, then hold
      if (hold_elapsed_s_ >= timing_.pause_s || hold_velocity_.isZero()) break;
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
      const double s = smooth_step(elapsed_s_ / duration_s_);
      last_ = platform::interpolate(braked_start(), blend_into_cue_ ? cue : to_, s);
      if (elapsed_s_ >= duration_s_) {
        if (state_ == MotionState::engaging) {
          state_ = pause_pending_ ? MotionState::paused : MotionState::running;
          // The rise ends at rest on the frozen cue: the hold is there.
          if (pause_pending_) begin_hold(Vector6d::Zero());
          pause_pending_ = false;
        }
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
