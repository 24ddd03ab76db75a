// Rigid-body equations of motion over the WGS-84 or a flat Earth (thesis eqs. 6.1-6.17,
// Stevens & Lewis 1.8), as pure functions of (parameters, forces, environment, t, state,
// controls). The integrator, the trim solver and the linearisation all call these.
//
// Rotating Earth (position p in ECEF, v = CG velocity w.r.t. the Earth in body axes):
//   dv/dt|b   = F/m + g - (omega_b/i + omega_e/i) x v      thesis eq. 6.5, g from eq. 6.6
//   dp/dt     = R_eb v
//   dq/dt     = 0.5 q (x) omega_b/e,  omega_b/e = omega_b/i - R_be omega_e/i
//   domega/dt = J^-1 [M - omega x (J omega + h_rotor)]     thesis eq. 6.17, with rotors
// Flat Earth: omega_e/i = 0, g = (0, 0, g0) in NED, p is the NED position.
// Units: SI, body axes x nose, y right wing, z down, moments about the CG.
#pragma once

#include <span>

#include "aircraft/aircraft_params.hpp"
#include "aircraft/environment.hpp"
#include "aircraft/force_model.hpp"
#include "aircraft/rigid_body_state.hpp"

namespace aw::aircraft {

// Gain of the quaternion norm control (Stevens & Lewis eq. 1.8-15), 1/s: small against
// the integrator's step-size limits yet enough to remove drift over a few seconds.
inline constexpr double quaternion_norm_gain_per_s = 1.0;

// Everything one evaluation produces: the derivative and the intermediate quantities
// that outputs and force models need.
struct MotionEvaluation {
  RigidBodyRates rates;
  // What the force model saw: filled only when there is a force model (a bare body's
  // derivative needs neither the local frame nor the air).
  FlightCondition condition;
  Wrench wrench;                       // about the CG, body axes
  Eigen::Vector3d gravity_b_mps2;      // g of eq. 6.6 (gravitation + centrifugal)
  Eigen::Vector3d earth_rate_b_radps;  // omega_e/i in body axes (zero when flat)
  Eigen::Matrix3d r_eb;                // body -> ECEF (flat: body -> NED)
};

// The flight condition at a state (frames, air-relative velocity, air data). Computes
// the air data only when with_air is true (a bare rigid body does not need it).
FlightCondition flight_condition(const AircraftParams& params, const Environment& env, double t_s,
                                 const RigidBodyState& state, bool with_air = true);
// The same, also giving the geodetic position it computed on the way.
FlightCondition flight_condition(const AircraftParams& params, const Environment& env, double t_s,
                                 const RigidBodyState& state, bool with_air, Geodetic& position);

// Geodetic position of the CG (flat Earth: the tangent-plane offset from the origin).
Geodetic geodetic_position(const AircraftParams& params, const Environment& env,
                           const RigidBodyState& state);

// Height of the CG above the ground below it (the ground-impact root), m.
double height_above_ground_m(const AircraftParams& params, const Environment& env,
                             const RigidBodyState& state);

// The derivative of the rigid-body state and, through model_xdot, of the force model's
// own states. forces may be null (no forces: a rigid body in vacuum). With forces, a
// non-null position receives the CG's geodetic position from the same inverse (for the
// outputs: its latitude and longitude cost two arc tangents the derivative does not need).
MotionEvaluation evaluate_motion(const AircraftParams& params, const ForceModel* forces,
                                 const Environment& env, double t_s, const RigidBodyState& state,
                                 std::span<const double> model_x, const ControlInputs& controls,
                                 std::span<double> model_xdot, Geodetic* position = nullptr);

// The same on the integrator's full vector (13 rigid-body numbers, then the model's):
// x and xdot have rigid_body_state_size + forces->state_size() items.
void state_derivative(const AircraftParams& params, const ForceModel* forces,
                      const Environment& env, double t_s, std::span<const double> x,
                      const ControlInputs& controls, std::span<double> xdot);

// Specific force (what an accelerometer reads) at a point r_b from the CG, body axes:
//   f = a_cg - g + omega_dot x r + omega x (omega x r),
// with a_cg the CG's acceleration w.r.t. inertial space expressed through eq. 6.4.
Eigen::Vector3d specific_force_at(const MotionEvaluation& eval, const RigidBodyState& state,
                                  const Eigen::Vector3d& r_b_m);

}  // namespace aw::aircraft
