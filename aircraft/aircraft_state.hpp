// What the aircraft reports each frame (issue item 5): position, velocities, attitude,
// rates, accelerations, local gravity, load factor and the specific force at the pilot's
// head — the washout's input, with the angular rate.
//
// Specific force is what an accelerometer reads: f = a - g at the CG (a: acceleration
// w.r.t. inertial space), and at the head r from the CG
//   f_head = f_cg + omega_dot x r + omega x (omega x r);
// at rest on the ground it reads (0, 0, -g) in a level body frame (DESIGN.md).
// Load factor n_z = -f_cg,z / g0 (1 in level flight). Units: SI, angles in radians.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>

#include "aircraft/aircraft_params.hpp"
#include "aircraft/attitude.hpp"
#include "aircraft/environment.hpp"
#include "aircraft/force_model.hpp"
#include "aircraft/geodetic.hpp"
#include "aircraft/rigid_body_state.hpp"

namespace aw::aircraft {

struct AircraftState {
  double t_s = 0.0;

  Eigen::Vector3d position_ecef_m = Eigen::Vector3d::Zero();
  Geodetic position;  // of the CG; alt_m above the ellipsoid (flat: datum)
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();  // flat Earth only: from origin
  double height_agl_m = 0.0;

  Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();  // w.r.t. the Earth
  Eigen::Vector3d v_b_mps = Eigen::Vector3d::Zero();    // w.r.t. the Earth, body axes
  Eigen::Vector3d v_air_b_mps = Eigen::Vector3d::Zero();
  double airspeed_mps = 0.0;
  double alpha_rad = 0.0;  // angle of attack, atan2(w, u) of the air-relative velocity
  double beta_rad = 0.0;   // sideslip, asin(v / V)
  double mach = 0.0;

  EulerAngles euler;                                         // 3-2-1, body w.r.t. local NED
  Eigen::Quaterniond q_nb = Eigen::Quaterniond::Identity();  // body -> NED

  Eigen::Vector3d omega_b_radps = Eigen::Vector3d::Zero();  // w.r.t. inertial space (gyro)
  Eigen::Vector3d omega_dot_b_radps2 = Eigen::Vector3d::Zero();

  Eigen::Vector3d gravity_ned_mps2 = Eigen::Vector3d::Zero();  // g of eq. 6.6
  Eigen::Vector3d f_cg_b_mps2 = Eigen::Vector3d::Zero();       // specific force at the CG
  Eigen::Vector3d f_head_b_mps2 = Eigen::Vector3d::Zero();     // ... at the pilot's head
  double load_factor = 0.0;

  AirState air;
  Wrench wrench;               // forces on the aircraft at this instant, body axes, about the CG
  bool ground_impact = false;  // the CG reached the ground; the simulation has stopped
};

// The outputs at one state: a pure function of the same arguments as the derivative.
AircraftState aircraft_state(const AircraftParams& params, const ForceModel* forces,
                             const Environment& env, double t_s, const RigidBodyState& state,
                             std::span<const double> model_x, const ControlInputs& controls);

}  // namespace aw::aircraft
