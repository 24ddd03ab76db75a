#include "aircraft/equations_of_motion.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <stdexcept>

#include "aircraft/atmosphere.hpp"
#include "aircraft/attitude.hpp"
#include "aircraft/earth_frames.hpp"
#include "aircraft/gravity.hpp"
#include "aircraft/wgs84.hpp"

namespace aw::aircraft {

namespace {

// Frames and position quantities shared by the flight condition and the derivative.
struct Kinematics {
  Eigen::Matrix3d r_eb;  // body -> ECEF (flat: body -> NED)
  Eigen::Matrix3d r_nb;  // body -> local NED
  Geodetic position;     // latitude and longitude only `with_angles`
};

// The derivative needs the height and the local frame, not the latitude and longitude:
// those only `with_angles` (for the outputs), as they cost two arc tangents.
Kinematics kinematics(const AircraftParams& params, const Environment& env,
                      const RigidBodyState& state, bool with_angles = false) {
  Kinematics k;
  k.r_eb = rotation_from_wxyz(state.q_wxyz);
  if (params.earth.model == EarthModel::flat) {
    k.r_nb = k.r_eb;
    const Geodetic& o = env.flat_origin;
    k.position.alt_m = o.alt_m - state.position_m.z();
    if (with_angles) {
      // Small-offset geodetic position on the tangent plane, for display.
      k.position.lat_rad =
          o.lat_rad + state.position_m.x() / (meridian_radius_m(o.lat_rad) + o.alt_m);
      k.position.lon_rad =
          o.lon_rad + state.position_m.y() /
                          ((prime_vertical_radius_m(o.lat_rad) + o.alt_m) * std::cos(o.lat_rad));
    }
  } else {
    LocalVertical vertical;
    if (with_angles) {
      k.position = ecef_to_geodetic(state.position_m, vertical);
    } else {
      k.position.alt_m = ecef_to_height_m(state.position_m, vertical);
    }
    k.r_nb = ned_to_ecef(vertical).transpose() * k.r_eb;
  }
  return k;
}

FlightCondition condition_from(const AircraftParams& params, const Environment& env, double t_s,
                               const RigidBodyState& state, const Kinematics& k, bool with_air) {
  FlightCondition c;
  c.t_s = t_s;
  c.r_nb = k.r_nb;
  c.omega_b_radps = state.omega_b_radps;
  c.gust_rate_b_radps = env.gust_rate_b_radps;
  c.v_ned_mps = k.r_nb * state.v_b_mps;
  c.v_air_b_mps = state.v_b_mps - k.r_nb.transpose() * env.wind_ned_mps - env.gust_b_mps;
  c.altitude_m = k.position.alt_m;
  c.ground_elevation_m = env.ground_elevation_m;
  c.height_agl_m = k.position.alt_m - env.ground_elevation_m;
  if (with_air) c.air = air_state(params.atmosphere, k.position.alt_m);
  return c;
}

}  // namespace

FlightCondition flight_condition(const AircraftParams& params, const Environment& env, double t_s,
                                 const RigidBodyState& state, bool with_air) {
  return condition_from(params, env, t_s, state, kinematics(params, env, state), with_air);
}

FlightCondition flight_condition(const AircraftParams& params, const Environment& env, double t_s,
                                 const RigidBodyState& state, bool with_air, Geodetic& position) {
  const Kinematics k = kinematics(params, env, state, true);
  position = k.position;
  return condition_from(params, env, t_s, state, k, with_air);
}

MotionEvaluation evaluate_motion(const AircraftParams& params, const ForceModel* forces,
                                 const Environment& env, double t_s, const RigidBodyState& state,
                                 std::span<const double> model_x, const ControlInputs& controls,
                                 std::span<double> model_xdot, Geodetic* position) {
  MotionEvaluation e;
  if (forces != nullptr) {
    // The force model needs the whole flight condition (local frame, air data).
    const Kinematics k = kinematics(params, env, state, position != nullptr);
    if (position != nullptr) *position = k.position;
    e.r_eb = k.r_eb;
    e.condition = condition_from(params, env, t_s, state, k, true);
    e.wrench = forces->evaluate(e.condition, controls, model_x, model_xdot);
  } else {
    // A bare body needs only its attitude; the flight condition is left at its defaults
    // (aircraft_state computes it for the outputs).
    e.r_eb = rotation_from_wxyz(state.q_wxyz);
  }

  const Eigen::Matrix3d r_be = e.r_eb.transpose();
  const Eigen::Vector3d& v = state.v_b_mps;
  const Eigen::Vector3d& w = state.omega_b_radps;
  const double m = params.mass.mass_kg;

  if (params.earth.model == EarthModel::flat) {
    e.earth_rate_b_radps.setZero();
    e.gravity_b_mps2 = r_be.col(2) * params.earth.gravity_mps2;  // R_bn (0, 0, g)
    e.rates.q_dot_wxyz = quaternion_derivative(state.q_wxyz, w, quaternion_norm_gain_per_s);
  } else {
    e.earth_rate_b_radps = r_be * earth_rate_ecef_radps();
    e.gravity_b_mps2 = r_be * gravity_ecef(state.position_m);  // eq. 6.6
    e.rates.q_dot_wxyz =
        quaternion_derivative(state.q_wxyz, w - e.earth_rate_b_radps, quaternion_norm_gain_per_s);
  }
  // Thesis eq. 6.5.
  e.rates.v_b_dot_mps2 =
      e.wrench.force_b_n / m + e.gravity_b_mps2 - (w + e.earth_rate_b_radps).cross(v);
  e.rates.position_dot_mps = e.r_eb * v;
  // Thesis eq. 6.17, with the rotors' angular momentum in the gyroscopic term.
  const Eigen::Matrix3d& j = params.mass.inertia_kgm2;
  const Eigen::Vector3d h = j * w + e.wrench.rotor_momentum_b_kgm2ps;
  e.rates.omega_dot_b_radps2 = j.inverse() * (e.wrench.moment_b_nm - w.cross(h));
  return e;
}

Geodetic geodetic_position(const AircraftParams& params, const Environment& env,
                           const RigidBodyState& state) {
  return kinematics(params, env, state, true).position;
}

double height_above_ground_m(const AircraftParams& params, const Environment& env,
                             const RigidBodyState& state) {
  LocalVertical unused;
  const double alt = params.earth.model == EarthModel::flat
                         ? env.flat_origin.alt_m - state.position_m.z()
                         : ecef_to_height_m(state.position_m, unused);
  return alt - env.ground_elevation_m;
}

void state_derivative(const AircraftParams& params, const ForceModel* forces,
                      const Environment& env, double t_s, std::span<const double> x,
                      const ControlInputs& controls, std::span<double> xdot) {
  const std::size_t n_model = forces != nullptr ? forces->state_size() : 0;
  if (x.size() != rigid_body_state_size + n_model || xdot.size() != x.size()) {
    throw std::invalid_argument("state_derivative: state vector has the wrong size");
  }
  const MotionEvaluation e = evaluate_motion(
      params, forces, env, t_s, unpack_state(x.first(rigid_body_state_size)),
      x.subspan(rigid_body_state_size), controls, xdot.subspan(rigid_body_state_size));
  pack_rates(e.rates, xdot.first(rigid_body_state_size));
}

Eigen::Vector3d specific_force_at(const MotionEvaluation& eval, const RigidBodyState& state,
                                  const Eigen::Vector3d& r_b_m) {
  const Eigen::Vector3d& w = state.omega_b_radps;
  // Eq. 6.4 read backwards: a_i - G = dv/dt|b + (omega_b/i + omega_e/i) x v
  //                                    + omega_e x (omega_e x p) - G
  //                                  = dv/dt|b + (omega_b/i + omega_e/i) x v - g.
  const Eigen::Vector3d f_cg = eval.rates.v_b_dot_mps2 +
                               (w + eval.earth_rate_b_radps).cross(state.v_b_mps) -
                               eval.gravity_b_mps2;
  return f_cg + eval.rates.omega_dot_b_radps2.cross(r_b_m) + w.cross(w.cross(r_b_m));
}

}  // namespace aw::aircraft
