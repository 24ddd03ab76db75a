#include "cueing/classical_washout.hpp"

#include <algorithm>
#include <cmath>

namespace aw::cueing {

namespace {

double scaled_limited(const ChannelGain& g, double x) {
  return std::clamp(g.scale * x, -g.limit, g.limit);
}

// Finite and physically possible: anything beyond 100 g or 50 rad/s is a broken source,
// treated like NaN rather than clamped into a plausible-looking cue.
constexpr double max_specific_force_mps2 = 1000.0;
constexpr double max_angular_rate_radps = 50.0;

bool valid(const Eigen::Vector3d& v, double bound) {
  for (Eigen::Index i = 0; i < 3; ++i) {
    if (!(std::abs(v[i]) <= bound)) return false;  // false for NaN too
  }
  return true;
}

// Translational-channel input a_W = L_IS f + g_W: the head's acceleration with gravity
// removed, in W, for the cab attitude beta.
Eigen::Vector3d inertial_acceleration(const WashoutParams& p, const Eigen::Matrix3d& l_is,
                                      const Eigen::Vector3d& f) {
  return l_is * f + Eigen::Vector3d(0.0, 0.0, p.gravity_mps2);
}

// Starts the high-pass filters in the steady state of a constant input (output zero), so
// a sustained input present at the start is not cued as a step.
void seed_high_pass(const WashoutParams& p, WashoutState& s, const WashoutInput& in) {
  const Eigen::Vector3d a = inertial_acceleration(p, s.r_wb, in.f_head_b_mps2);
  for (std::size_t i = 0; i < 3; ++i) {
    set_steady_state(p.translational_high_pass[i], s.translational_high_pass[i],
                     scaled_limited(p.translational[i], a[static_cast<Eigen::Index>(i)]));
    set_steady_state(
        p.rotational_high_pass[i], s.rotational_high_pass[i],
        scaled_limited(p.rotational[i], in.omega_b_radps[static_cast<Eigen::Index>(i)]));
  }
}

// Roll and pitch sines and cosines read from R_wb = Rz Ry Rx (third row:
// -sin(pitch), cos(pitch) sin(roll), cos(pitch) cos(roll)), saving the trigonometry.
struct RollPitch {
  double sr, cr, sp, cp;
};
RollPitch roll_pitch_of(const Eigen::Matrix3d& r) {
  const double cp = std::hypot(r(2, 1), r(2, 2));
  return {r(2, 1) / cp, r(2, 2) / cp, -r(2, 0), cp};
}

Eigen::Matrix3d to_euler_rates(const RollPitch& a) {
  Eigen::Matrix3d t;
  t << 1.0, a.sr * a.sp / a.cp, a.cr * a.sp / a.cp,  //
      0.0, a.cr, -a.sr,                              //
      0.0, a.sr / a.cp, a.cr / a.cp;
  return t;
}

Eigen::Matrix3d to_body_rates(const RollPitch& a) {
  Eigen::Matrix3d t;
  t << 1.0, 0.0, -a.sp,        //
      0.0, a.cr, a.sr * a.cp,  //
      0.0, -a.sr, a.cr * a.cp;
  return t;
}

void translational_channel(const WashoutParams& p, WashoutState& s, const Eigen::Vector3d& a_w,
                           WashoutOutput& out) {
  for (std::size_t i = 0; i < 3; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    const double a = scaled_limited(p.translational[i], a_w[e]);
    out.a_hp_w_mps2[e] =
        cascade_step(p.translational_high_pass[i], s.translational_high_pass[i], a);
    out.v_w_mps[e] = filter_step(s.integrator, s.velocity[i], out.a_hp_w_mps2[e]);
    out.pose.p_w_m[e] = filter_step(s.integrator, s.position[i], out.v_w_mps[e]);
  }
}

// Tilt coordination: gravity in the tilted cab supplies the sustained f_x, f_y.
void tilt_channel(const WashoutParams& p, WashoutState& s, const Eigen::Vector3d& f,
                  WashoutOutput& out) {
  for (std::size_t i = 0; i < 2; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    out.f_lp_b_mps2[e] =
        cascade_step(p.tilt_low_pass[i], s.tilt_low_pass[i], scaled_limited(p.tilt[i], f[e]));
  }
  const double g = p.gravity_mps2;
  const double lim = p.tilt_angle_limit_rad;
  const double pitch_target =
      std::clamp(std::asin(std::clamp(out.f_lp_b_mps2.x() / g, -1.0, 1.0)), -lim, lim);
  const double roll_target =
      std::clamp(-std::asin(std::clamp(out.f_lp_b_mps2.y() / g, -1.0, 1.0)), -lim, lim);
  const double step_max = p.tilt_rate_limit_radps * p.sample_period_s();
  const Eigen::Vector2d before = s.last.tilt_rad;
  out.tilt_rad.x() = before.x() + std::clamp(roll_target - before.x(), -step_max, step_max);
  out.tilt_rad.y() = before.y() + std::clamp(pitch_target - before.y(), -step_max, step_max);
}

// Rotational channel: high-passed body rates, turned into Euler rates, integrated.
void rotational_channel(const WashoutParams& p, WashoutState& s, const Eigen::Matrix3d& r_wb,
                        const Eigen::Vector3d& omega, WashoutOutput& out) {
  for (std::size_t i = 0; i < 3; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    out.omega_hp_radps[e] = cascade_step(p.rotational_high_pass[i], s.rotational_high_pass[i],
                                         scaled_limited(p.rotational[i], omega[e]));
  }
  const Eigen::Vector3d euler_rates = to_euler_rates(roll_pitch_of(r_wb)) * out.omega_hp_radps;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto e = static_cast<Eigen::Index>(i);
    out.beta_rot_rad[e] = filter_step(s.integrator, s.euler_angle[i], euler_rates[e]);
  }
}

}  // namespace

Eigen::Matrix3d body_to_euler_rates(double roll, double pitch) {
  return to_euler_rates({std::sin(roll), std::cos(roll), std::sin(pitch), std::cos(pitch)});
}

Eigen::Matrix3d euler_to_body_rates(double roll, double pitch) {
  return to_body_rates({std::sin(roll), std::cos(roll), std::sin(pitch), std::cos(pitch)});
}

WashoutState make_washout_state(const WashoutParams& p) {
  WashoutState s;
  s.integrator = integrator(p.integrator, p.sample_period_s());
  for (std::size_t i = 0; i < 3; ++i) {
    s.translational_high_pass[i] = make_memory(p.translational_high_pass[i]);
    s.rotational_high_pass[i] = make_memory(p.rotational_high_pass[i]);
    s.velocity[i] = make_memory(s.integrator);
    s.position[i] = make_memory(s.integrator);
    s.euler_angle[i] = make_memory(s.integrator);
  }
  for (std::size_t i = 0; i < 2; ++i) s.tilt_low_pass[i] = make_memory(p.tilt_low_pass[i]);
  s.last.f_cue_b_mps2 = {0.0, 0.0, -p.gravity_mps2};
  s.last.f_head_b_mps2 = {0.0, 0.0, -p.gravity_mps2};
  return s;
}

WashoutOutput washout_step(const WashoutParams& p, WashoutState& s, const WashoutInput& in) {
  if (!valid(in.f_head_b_mps2, max_specific_force_mps2) ||
      !valid(in.omega_b_radps, max_angular_rate_radps)) {
    ++s.fault_count;
    s.last.fault_count = s.fault_count;
    WashoutOutput held = s.last;
    held.held = true;
    return held;
  }
  if (in.paused) {
    s.paused = true;
    WashoutOutput held = s.last;
    held.held = true;
    return held;
  }
  const platform::Pose previous = s.last.pose;
  if (!s.started) {
    for (std::size_t i = 0; i < 2; ++i) {
      set_steady_state(p.tilt_low_pass[i], s.tilt_low_pass[i], 0.0);
    }
    seed_high_pass(p, s, in);
    s.started = true;
  }
  // A resume goes on from the frozen state as if the pause had not been: restarting the
  // high-pass filters there would drop the memory that washes out the integrators'
  // velocity, and the position would drift on at it for good.
  s.paused = false;

  WashoutOutput out;
  out.f_head_b_mps2 = in.f_head_b_mps2;
  out.omega_b_radps = in.omega_b_radps;
  // The cab's attitude first: the tilt from this frame's input, the rotational channel's
  // angles through the Euler-rate transform at the last frame's attitude (the one term
  // that would otherwise make the frame implicit). The translational channel then takes
  // L_IS f + g at this frame's attitude, as the continuous washout does; at the last
  // frame's it lagged the tilt by a frame, which at 40 Hz moved the surge's path by 4 %
  // of its excursion against 400 Hz.
  tilt_channel(p, s, in.f_head_b_mps2, out);
  rotational_channel(p, s, s.r_wb, in.omega_b_radps, out);
  out.pose.roll_rad = out.beta_rot_rad.x() + out.tilt_rad.x();
  out.pose.pitch_rad = out.beta_rot_rad.y() + out.tilt_rad.y();
  out.pose.yaw_rad = out.beta_rot_rad.z();
  s.r_wb = platform::rotation_wb(out.pose.roll_rad, out.pose.pitch_rad, out.pose.yaw_rad);
  translational_channel(p, s, inertial_acceleration(p, s.r_wb, in.f_head_b_mps2), out);

  // The cue as the pilot's head receives it.
  const double t = p.sample_period_s();
  const double g = p.gravity_mps2;
  out.f_cue_b_mps2 = s.r_wb.transpose() * (out.a_hp_w_mps2 - Eigen::Vector3d(0.0, 0.0, g));
  const Eigen::Vector3d beta_rate((out.pose.roll_rad - previous.roll_rad) / t,
                                  (out.pose.pitch_rad - previous.pitch_rad) / t,
                                  (out.pose.yaw_rad - previous.yaw_rad) / t);
  out.omega_cue_b_radps = to_body_rates(roll_pitch_of(s.r_wb)) * beta_rate;
  out.fault_count = s.fault_count;
  s.last = out;
  return out;
}

}  // namespace aw::cueing
