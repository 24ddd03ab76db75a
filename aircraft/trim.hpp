// Trim: the equilibria of thesis 6.3 found with KINSOL, and the linear models about them.
//
// A trim point is a state whose body-axis velocity and angular velocity do not change
// (Stevens & Lewis 3.6): dv_b/dt = 0 and domega_b/dt = 0 (thesis eqs. 6.5 and 6.17 set to
// zero), plus the constraints that fix the flight path:
//   straight flight at flight-path angle gamma:   (R_nb v_b)_down = -V sin(gamma), phi = 0
//   coordinated turn at turn rate psi_dot:       body rates = psi_dot (-s_theta, s_phi c_theta,
//                                                c_phi c_theta), beta = 0, phi solved
//   pull-up at pitch rate theta_dot:             q = theta_dot, phi = 0 (the instant of a
//                                                 pull-up through level flight)
//   steady-heading sideslip at beta:             beta given, phi and the lateral controls solved
//   power-limited:                               throttle given, gamma solved instead
//   on the ground:                               height, pitch and roll that balance the gear
//                                                 (vertical force, pitch and roll moments)
// The force model's own states (engine power, rpm, actuator lags) sit at their own
// equilibrium for the candidate controls (ForceModel::initial_state_at).
// Units: SI; angles in radians.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "aircraft/aircraft_params.hpp"
#include "aircraft/environment.hpp"
#include "aircraft/modes.hpp"
#include "aircraft/rigid_body_state.hpp"
#include "aircraft/simulation.hpp"

namespace aw::aircraft {

enum class TrimKind { straight, turn, pull_up, sideslip, ground };

struct TrimTarget {
  TrimKind kind = TrimKind::straight;
  double airspeed_mps = 50.0;  // true airspeed
  double altitude_m = 1000.0;  // above the ellipsoid (flat Earth: above the datum)
  double lat_rad = 0.0, lon_rad = 0.0, heading_rad = 0.0;
  double gamma_rad = 0.0;          // straight, turn, sideslip
  double turn_rate_radps = 0.0;    // turn
  double pull_up_radps = 0.0;      // pull_up
  double beta_rad = 0.0;           // sideslip
  std::optional<double> throttle;  // fixed throttle: gamma is solved
  double flaps_deg = 0.0;
  double ground_elevation_m = 0.0;             // the ground below (ground trims stand on it)
  double brake_left = 1.0, brake_right = 1.0;  // ground trims: the brakes as set
};

// Below this dynamic pressure (1 Pa: 1.3 m/s at sea level) a trim reports no coefficients.
inline constexpr double kMinCoefficientQbarPa = 1.0;

struct TrimResult {
  bool converged = false;
  std::string message;  // the reason in words; names the limit that stopped a failed trim
  long iterations = 0;
  double residual_norm = 0.0;  // scaled max-norm of the residuals

  double alpha_rad = 0.0, beta_rad = 0.0, theta_rad = 0.0, phi_rad = 0.0, gamma_rad = 0.0;
  ControlInputs controls;
  InitialCondition initial;  // the trimmed state as an initial condition
  RigidBodyState state;
  std::vector<double> model_x;

  // Equilibrium report (thesis 6.3.2): wind-axis lift and drag, coefficients on the
  // reference area, pitching-moment coefficient about the CG (zero at trim), total thrust.
  // The coefficients are NaN where the dynamic pressure is below kMinCoefficientQbarPa (at
  // rest on the ground, or without an airframe): there they are ratios of rounding errors.
  double thrust_n = 0.0, lift_n = 0.0, drag_n = 0.0, side_force_n = 0.0;
  double cl = 0.0, cd = 0.0, cm_cg = 0.0, qbar_pa = 0.0;
  double elevator_rad = 0.0, aileron_rad = 0.0, rudder_rad = 0.0;  // surface deflections
};

TrimResult trim(const Aircraft& aircraft, const TrimTarget& target,
                const std::optional<TrimResult>& guess = std::nullopt);

// Linear model about a trim: states [u, v, w, p, q, r, phi, theta, psi, north, east, down]
// (body velocity w.r.t. Earth, body rates, Euler angles, NED position), inputs
// [elevator, aileron, rudder, throttle] (fractions as in ControlInputs).
// The full linearisation (a_full, b_full: these 12 states, then the force model's own
// states in its order) is reduced to the 12 rigid-body states on its slow invariant
// subspace (reduce_to_slow_subspace, modes.hpp), so a's eigenvalues are exactly the full
// system's rigid-body ones: an alpha-dot filter or an actuator lag is followed, not frozen.
// The force model's states need not all be fast: a propeller's rpm may be about as fast as
// the short period. The reduction keeps the subspace that grows out of the quasi-steady one
// (H0 = -A22^-1 A21) either way, and reports what it eliminated (force_model_modes,
// slowest_eliminated_radps) so a reader can see whether the split is a separation of time
// scales; a_full holds them all.
struct LinearModel {
  Eigen::MatrixXd a, b;
  Eigen::MatrixXd a_full, b_full;
  std::vector<Mode> force_model_modes;
  double slowest_eliminated_radps = 0.0;
  bool reduction_converged = true;  // false: the model's states are held at trim instead
  Eigen::Matrix4d a_long;           // [u, w, q, theta]
  Eigen::Matrix4d a_lat;            // [v, p, r, phi]
  std::vector<Mode> modes;
};
LinearModel linearise(const Aircraft& aircraft, const TrimTarget& target, const TrimResult& trim);

}  // namespace aw::aircraft
