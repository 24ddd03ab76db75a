#include "aircraft/airframe.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/units.hpp"

namespace aw::aircraft {

namespace {

// Below this airspeed the normalised rates (x b/2V) are meaningless and set to zero; the
// forces they scale vanish with qbar anyway.
constexpr double min_speed_for_rates_mps = 1.0;

// The alpha-dot filter's weight: 0 (frozen) below half the speed at which rates become
// non-dimensional, 1 (x' = (alpha - x) / tau) from that speed on, a smoothstep between.
// At a walking pace alpha = atan2(w, u) means nothing and swings through 180 deg whenever
// u changes sign, as it does for an aircraft rocking on its gear after it stops, and a
// filter chasing it at 1/tau made CVODE take 30 steps a frame there. alpha-dot is used
// only from min_speed_for_rates_mps on, where the filter is the plain one.
double alpha_filter_weight(double airspeed_mps) {
  const double s = std::clamp(
      (airspeed_mps - 0.5 * min_speed_for_rates_mps) / (0.5 * min_speed_for_rates_mps), 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

// a - b wrapped into (-pi, pi]: the filter tracks alpha across the +-180 deg seam (a
// tailwind on the ground) without a jump of 2 pi.
double angle_difference_rad(double a, double b) {
  const double d = a - b;
  return std::abs(d) <= std::numbers::pi ? d : std::remainder(d, 2.0 * std::numbers::pi);
}

}  // namespace

Airframe::Airframe(AirframeParams params) : p_(std::move(params)) {
  std::size_t n = 0;
  for (std::size_t s = 0; s < surface_count; ++s) {
    if (p_.controls.surfaces[s].time_constant_s > 0.0) surface_state_[s] = n++;
  }
  if (p_.aero.uses(AeroVariable::alpha_dot_hat)) alpha_filter_state_ = n++;
  jet_first_ = n;
  n += p_.propulsion.jets.size();
  piston_first_ = n;
  n += p_.propulsion.pistons.size();
  if (p_.gear && p_.gear->runway.roughness_amplitude_m > 0.0) distance_state_ = n++;
  state_size_ = n;
}

void Airframe::initial_state(const ControlInputs& controls, std::span<double> x) const {
  FlightCondition still;
  still.air = AirState{};
  initial_state_at(still, controls, x);
}

void Airframe::initial_state_at(const FlightCondition& fc, const ControlInputs& controls,
                                std::span<double> x) const {
  const SurfaceDeflections cmd = commanded_deflections(p_.controls, controls);
  for (std::size_t s = 0; s < surface_count; ++s) {
    if (surface_state_[s]) x[*surface_state_[s]] = cmd.rad[s];
  }
  if (alpha_filter_state_) x[*alpha_filter_state_] = air_angles(fc.v_air_b_mps).alpha_rad;
  for (std::size_t i = 0; i < p_.propulsion.jets.size(); ++i) {
    x[jet_first_ + i] = jet_commanded_power_percent(p_.propulsion.jets[i], controls.throttle);
  }
  for (std::size_t i = 0; i < p_.propulsion.pistons.size(); ++i) {
    // The propeller speed where engine and propeller torques balance, by bisection (the
    // net torque falls monotonically with speed for the tables in use).
    const PistonEngineParams& e = p_.propulsion.pistons[i];
    const double axial = fc.v_air_b_mps.dot(e.thrust_line.direction_b);
    auto net = [&](double w) {
      return piston_propeller(e, controls.throttle, fc.air, axial, w).speed_rate_radps2;
    };
    double lo = 0.0;
    double hi = 3.0 * e.rated_speed_radps;
    if (net(hi) > 0.0) {
      x[piston_first_ + i] = hi;
      continue;
    }
    for (int k = 0; k < 100; ++k) {
      const double mid = 0.5 * (lo + hi);
      (net(mid) > 0.0 ? lo : hi) = mid;
    }
    x[piston_first_ + i] = 0.5 * (lo + hi);
  }
  if (distance_state_) x[*distance_state_] = 0.0;
}

double Airframe::rolled_distance(std::span<const double> x) const {
  return distance_state_ ? x[*distance_state_] : 0.0;
}

AirframeOutputs Airframe::outputs(const FlightCondition& fc, const ControlInputs& u,
                                  std::span<const double> x, std::span<double> xdot) const {
  AirframeOutputs out;
  // Flight controls: commanded deflections, through the actuator lags where there are any.
  const SurfaceDeflections cmd = commanded_deflections(p_.controls, u);
  out.surfaces = cmd;
  for (std::size_t s = 0; s < surface_count; ++s) {
    if (!surface_state_[s]) continue;
    const std::size_t i = *surface_state_[s];
    const SurfaceParams& sp = p_.controls.surfaces[s];
    out.surfaces.rad[s] = limit_deflection(sp, x[i]);
    xdot[i] = (cmd.rad[s] - x[i]) / sp.time_constant_s;
  }

  // Air data.
  out.air = air_angles(fc.v_air_b_mps);
  const double v = out.air.speed_mps;
  out.qbar_pa = 0.5 * fc.air.density_kgpm3 * v * v;
  const ReferenceGeometry& ref = p_.aero.reference;
  double alpha_dot = 0.0;
  if (alpha_filter_state_) {
    const std::size_t i = *alpha_filter_state_;
    alpha_dot = angle_difference_rad(out.air.alpha_rad, x[i]) / p_.aero.alpha_dot_time_constant_s;
    xdot[i] = alpha_filter_weight(v) * alpha_dot;
  }

  AeroInputs in;
  using V = AeroVariable;
  in[V::alpha_rad] = out.air.alpha_rad;
  in[V::alpha_deg] = units::to_deg(out.air.alpha_rad);
  in[V::beta_rad] = out.air.beta_rad;
  in[V::beta_deg] = units::to_deg(out.air.beta_rad);
  in[V::abs_beta_rad] = std::abs(out.air.beta_rad);
  in[V::abs_beta_deg] = std::abs(in[V::beta_deg]);
  if (v >= min_speed_for_rates_mps) {
    // Rates relative to the air mass: rotational turbulence acts like the opposite rate.
    const Eigen::Vector3d w = fc.omega_b_radps - fc.gust_rate_b_radps;
    in[V::p_hat] = w.x() * ref.span_m / (2.0 * v);
    in[V::q_hat] = w.y() * ref.chord_m / (2.0 * v);
    in[V::r_hat] = w.z() * ref.span_m / (2.0 * v);
    in[V::alpha_dot_hat] = alpha_dot * ref.chord_m / (2.0 * v);
  }
  in[V::elevator_rad] = out.surfaces[Surface::elevator];
  in[V::aileron_rad] = out.surfaces[Surface::aileron];
  in[V::rudder_rad] = out.surfaces[Surface::rudder];
  in[V::flaps_rad] = out.surfaces[Surface::flaps];
  in[V::elevator_deg] = units::to_deg(in[V::elevator_rad]);
  in[V::aileron_deg] = units::to_deg(in[V::aileron_rad]);
  in[V::rudder_deg] = units::to_deg(in[V::rudder_rad]);
  in[V::flaps_deg] = units::to_deg(in[V::flaps_rad]);
  in[V::mach] = v / fc.air.speed_of_sound_mps;
  in[V::altitude_m] = fc.altitude_m;
  in[V::height_agl_m] = fc.height_agl_m;
  // Ground effect is a function of the wing's height: that of the aerodynamic reference
  // point, not the CG's.
  const double h_ref_m = fc.height_agl_m - (fc.r_nb * (ref.aero_reference_m - p_.cg_m)).z();
  in[V::height_agl_over_span] = h_ref_m / ref.span_m;

  // Aerodynamics about the reference point, moved to the CG (thesis eq. 6.20).
  out.coefficients = evaluate_coefficients(p_.aero, in);
  out.aero =
      aero_wrench(p_.aero, out.coefficients, out.qbar_pa, out.air.alpha_rad, out.air.beta_rad);
  Wrench& total = out.total;
  total.force_b_n = out.aero.force_b_n;
  total.moment_b_nm =
      moment_about_cg(out.aero.moment_ref_b_nm, out.aero.force_b_n, ref.aero_reference_m, p_.cg_m);

  // Engines.
  for (std::size_t i = 0; i < p_.propulsion.jets.size(); ++i) {
    const JetEngineParams& e = p_.propulsion.jets[i];
    const std::size_t s = jet_first_ + i;
    const double power = std::clamp(x[s], 0.0, 100.0);
    xdot[s] = stevens_lewis_power_rate(x[s], jet_commanded_power_percent(e, u.throttle));
    const double thrust = jet_thrust_n(e, power, fc.altitude_m, in[V::mach]);
    const Eigen::Vector3d f = thrust * e.thrust_line.direction_b;
    total.force_b_n += f;
    total.moment_b_nm += (e.thrust_line.position_m - p_.cg_m).cross(f);
    total.rotor_momentum_b_kgm2ps += e.rotor_momentum_b_kgm2ps;
    out.thrust_n[i] = thrust;
  }
  for (std::size_t i = 0; i < p_.propulsion.pistons.size(); ++i) {
    const PistonEngineParams& e = p_.propulsion.pistons[i];
    const std::size_t s = piston_first_ + i;
    const Eigen::Vector3d& d = e.thrust_line.direction_b;
    const PropellerOutput prop =
        piston_propeller(e, u.throttle, fc.air, fc.v_air_b_mps.dot(d), x[s]);
    xdot[s] = prop.speed_rate_radps2;
    const Eigen::Vector3d f = prop.thrust_n * d;
    total.force_b_n += f;
    // The engine turns the propeller one way and the airframe the other.
    total.moment_b_nm += (e.thrust_line.position_m - p_.cg_m).cross(f) -
                         e.propeller.sense * prop.engine_torque_nm * d;
    total.rotor_momentum_b_kgm2ps +=
        e.propeller.sense * e.propeller.inertia_kgm2 * std::max(0.0, x[s]) * d;
    out.thrust_n[p_.propulsion.jets.size() + i] = prop.thrust_n;
    out.engine_rpm[i] = x[s] * 60.0 / (2.0 * std::numbers::pi);
  }

  // Landing gear.
  if (p_.gear) {
    out.gear = gear_wrench(*p_.gear, fc, u, p_.cg_m, rolled_distance(x));
    total.force_b_n += out.gear.force_b_n;
    total.moment_b_nm += out.gear.moment_b_nm;
  }
  if (distance_state_) {
    xdot[*distance_state_] = fc.v_ned_mps.head<2>().norm();
  }
  return out;
}

Wrench Airframe::evaluate(const FlightCondition& condition, const ControlInputs& controls,
                          std::span<const double> x, std::span<double> xdot) const {
  return outputs(condition, controls, x, xdot).total;
}

std::size_t Airframe::root_count() const {
  return p_.gear ? p_.gear->points.size() : 0;
}

void Airframe::roots(const FlightCondition& condition, std::span<const double> x,
                     std::span<double> g) const {
  if (!p_.gear) return;
  for (std::size_t i = 0; i < p_.gear->points.size(); ++i) {
    g[i] = contact_root_m(*p_.gear, p_.gear->points[i], condition, p_.cg_m, rolled_distance(x));
  }
}

std::optional<std::uint64_t> Airframe::loaded_contacts(const FlightCondition& condition,
                                                       std::span<const double> x) const {
  if (!p_.gear) return std::uint64_t{0};
  if (p_.gear->points.size() > 64) return std::nullopt;
  std::uint64_t loaded = 0;
  for (std::size_t i = 0; i < p_.gear->points.size(); ++i) {
    const ContactLoad load =
        contact_load(*p_.gear, p_.gear->points[i], condition, p_.cg_m, rolled_distance(x));
    if (load.normal_n > 0.0) loaded |= std::uint64_t{1} << i;
  }
  return loaded;
}

bool Airframe::continuous_at_rising_root(std::size_t i, const FlightCondition& condition,
                                         std::span<const double> /*x*/) const {
  return p_.gear && i < p_.gear->points.size() &&
         contact_leaves_smoothly(p_.gear->points[i], condition, p_.cg_m);
}

AirframeParams read_airframe_params(const YamlMap& root, const Eigen::Vector3d& cg_m) {
  AirframeParams p;
  p.cg_m = cg_m;
  const ReferenceGeometry ref = read_reference_geometry(root.map("reference"));
  p.aero = read_aero_params(root.map("aerodynamics"), ref);
  if (const auto propulsion = root.optional_map("propulsion")) {
    p.propulsion = read_propulsion_params(*propulsion);
  }
  if (const auto gear = root.optional_map("gear")) p.gear = read_gear_params(*gear);
  p.controls = read_controls_params(root.map("controls"));
  return p;
}

std::unique_ptr<ForceModel> read_force_model(const YamlMap& root, const Eigen::Vector3d& cg_m) {
  return std::make_unique<Airframe>(read_airframe_params(root, cg_m));
}

}  // namespace aw::aircraft
