#include "aircraft/aircraft_state.hpp"

#include <array>
#include <cmath>
#include <vector>

#include "aircraft/earth_frames.hpp"
#include "aircraft/equations_of_motion.hpp"
#include "common/units.hpp"

namespace aw::aircraft {

AircraftState aircraft_state(const AircraftParams& params, const ForceModel* forces,
                             const Environment& env, double t_s, const RigidBodyState& state,
                             std::span<const double> model_x, const ControlInputs& controls) {
  // The model's derivatives are not output; a small model's go on the stack, so a frame
  // allocates nothing.
  std::array<double, 32> small{};
  std::vector<double> large;
  std::span<double> model_xdot(small.data(), model_x.size());
  if (model_x.size() > small.size()) {
    large.assign(model_x.size(), 0.0);
    model_xdot = large;
  }
  AircraftState s;
  const MotionEvaluation e =
      evaluate_motion(params, forces, env, t_s, state, model_x, controls, model_xdot, &s.position);
  const FlightCondition c =
      forces != nullptr ? e.condition : flight_condition(params, env, t_s, state, true, s.position);

  s.t_s = t_s;
  if (params.earth.model == EarthModel::flat) {
    s.position_ned_m = state.position_m;
    s.position_ecef_m = geodetic_to_ecef(s.position);
  } else {
    s.position_ecef_m = state.position_m;
  }
  s.height_agl_m = c.height_agl_m;

  s.v_b_mps = state.v_b_mps;
  s.v_ned_mps = c.v_ned_mps;
  s.v_air_b_mps = c.v_air_b_mps;
  s.airspeed_mps = c.v_air_b_mps.norm();
  if (s.airspeed_mps > 0.0) {
    s.alpha_rad = std::atan2(c.v_air_b_mps.z(), c.v_air_b_mps.x());
    s.beta_rad = std::asin(c.v_air_b_mps.y() / s.airspeed_mps);
  }
  s.air = c.air;
  s.mach = s.airspeed_mps / s.air.speed_of_sound_mps;

  s.euler = euler_from_rotation(c.r_nb);
  s.q_nb = Eigen::Quaterniond(c.r_nb).normalized();
  s.omega_b_radps = state.omega_b_radps;
  s.omega_dot_b_radps2 = e.rates.omega_dot_b_radps2;

  s.gravity_ned_mps2 = c.r_nb * e.gravity_b_mps2;
  s.f_cg_b_mps2 = specific_force_at(e, state, Eigen::Vector3d::Zero());
  s.f_head_b_mps2 = specific_force_at(e, state, params.pilot_head_b_m());
  s.load_factor = -s.f_cg_b_mps2.z() / units::g0;
  s.wrench = e.wrench;
  return s;
}

}  // namespace aw::aircraft
