// The classical washout (thesis Fig. 4.5 after Reid & Nahon 1985, UTIAS report 296):
//
//   translational   a_W = L_IS(beta) f + g_W                 f: specific force at the
//                   a_hp = HP( clamp(k_a a_W) )               pilot's head, body axes
//                   p_W = integral integral a_hp              (at rest (0, 0, -g))
//   tilt            f_lp = LP( clamp(k_t f_x,y) )
//                   theta_t = asin(f_lp,x / g),  phi_t = -asin(f_lp,y / g)
//                   limited to +/- angle limit and rate limited (default 3 deg/s)
//   rotational      w_hp = HP( clamp(k_w w) )                 w: body rates p, q, r
//                   beta_r = integral T_s(beta) w_hp          T_s: body rates -> Euler rates
//   sum             beta = beta_r + (phi_t, theta_t, 0)
//
// L_IS = R_wb(beta) = Rz Ry Rx (platform/pose.hpp) uses this frame's attitude (the tilt and
// rotational channels run first); T_s(beta) the previous frame's. Frames: body axes x forward, y
// right, z down; platform world frame W x forward, y right, z down, g_W = (0, 0, g).
//
// The output Pose is the motion of the PILOT'S HEAD relative to its neutral position, in W:
// p_w_m is the head displacement and the angles are the cab attitude. The platform library
// converts it into the pose of the upper-platform centre and applies the workspace, leg and
// servo limits; nothing here knows about them.
//
// Non-finite input, or input beyond 1000 m/s^2 or 50 rad/s, never reaches the output: the
// step is skipped, the last output is held and the fault is counted. While paused the output is
// frozen, and the resume goes on from the frozen state as if the pause had not been: an input
// that changed meanwhile is an onset at the resume. Units: m, m/s, m/s^2, rad, rad/s, seconds.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

#include "cueing/filter_cascade.hpp"
#include "cueing/washout_params.hpp"
#include "platform/pose.hpp"

namespace aw::cueing {

struct WashoutInput {
  Eigen::Vector3d f_head_b_mps2 = {0.0, 0.0, -9.80665};     // specific force at the head, body
  Eigen::Vector3d omega_b_radps = Eigen::Vector3d::Zero();  // body rates p, q, r
  bool paused = false;
};

// The pose and every intermediate signal; the first seven are the plots of thesis 8.5.2.
struct WashoutOutput {
  Eigen::Vector3d f_head_b_mps2 = Eigen::Vector3d::Zero();   // 1 input specific force
  Eigen::Vector3d a_hp_w_mps2 = Eigen::Vector3d::Zero();     // 2 high-passed acceleration, W
  platform::Pose pose;                                       // 3 pose.p_w_m = position
  Eigen::Vector2d f_lp_b_mps2 = Eigen::Vector2d::Zero();     // 4 low-passed f_x, f_y (tilt)
  Eigen::Vector3d omega_b_radps = Eigen::Vector3d::Zero();   // 5 input body rates
  Eigen::Vector3d omega_hp_radps = Eigen::Vector3d::Zero();  // 6 high-passed body rates
  Eigen::Vector3d beta_rot_rad = Eigen::Vector3d::Zero();    // 7 integrated (roll, pitch, yaw)

  Eigen::Vector2d tilt_rad = Eigen::Vector2d::Zero();  // tilt coordination (roll, pitch)
  Eigen::Vector3d v_w_mps = Eigen::Vector3d::Zero();   // head velocity in W
  // The cue the platform delivers: specific force at the head in cab axes (gravity in the
  // tilted cab plus the commanded acceleration) and the cab's body angular rate.
  Eigen::Vector3d f_cue_b_mps2 = {0.0, 0.0, -9.80665};
  Eigen::Vector3d omega_cue_b_radps = Eigen::Vector3d::Zero();

  bool held = false;              // this frame's input was rejected or the run is paused
  std::uint64_t fault_count = 0;  // invalid inputs rejected so far
};

struct WashoutState {
  std::array<CascadeMemory, 3> translational_high_pass;
  std::array<FilterMemory, 3> velocity;
  std::array<FilterMemory, 3> position;
  std::array<CascadeMemory, 2> tilt_low_pass;
  std::array<CascadeMemory, 3> rotational_high_pass;
  std::array<FilterMemory, 3> euler_angle;
  FilterCoefficients integrator;  // the sampled 1/s shared by every channel
  WashoutOutput last;
  Eigen::Matrix3d r_wb = Eigen::Matrix3d::Identity();  // R_wb of last.pose (L_IS)
  bool started = false;  // the first valid input sets the filters' steady state
  bool paused = false;
  std::uint64_t fault_count = 0;
};

// A state at rest in the neutral pose.
WashoutState make_washout_state(const WashoutParams& params);

// One frame. Pure in (params, state, input) -> (state, output); no clock, no I/O.
WashoutOutput washout_step(const WashoutParams& params, WashoutState& state,
                           const WashoutInput& input);

// T_s: body rates -> Euler-angle rates for 3-2-1 angles (the Euler kinematic equations,
// Stevens & Lewis ch. 1), and
// its inverse. Singular at pitch = +/-90 deg, far outside any platform's reach.
Eigen::Matrix3d body_to_euler_rates(double roll_rad, double pitch_rad);
Eigen::Matrix3d euler_to_body_rates(double roll_rad, double pitch_rad);

}  // namespace aw::cueing
