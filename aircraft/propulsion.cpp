#include "aircraft/propulsion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "aircraft/reference_point.hpp"
#include "common/units.hpp"

namespace aw::aircraft {

double jet_commanded_power_percent(const JetEngineParams& p, double throttle) {
  if (!std::isfinite(throttle)) throttle = 0.0;
  return p.power_gearing(std::clamp(throttle, 0.0, 1.0));
}

double stevens_lewis_rtau(double dp) {
  if (dp <= 25.0) return 1.0;
  if (dp >= 50.0) return 0.1;
  return 1.9 - 0.036 * dp;
}

double stevens_lewis_power_rate(double power, double commanded) {
  double target = commanded;
  double k = 5.0;
  if (commanded >= 50.0) {
    if (power < 50.0) {
      target = 60.0;
      k = stevens_lewis_rtau(target - power);
    }
  } else if (power >= 50.0) {
    target = 40.0;
  } else {
    k = stevens_lewis_rtau(target - power);
  }
  return k * (target - power);
}

double jet_thrust_n(const JetEngineParams& p, double power, double altitude_m, double mach) {
  const double mil = p.thrust_mil_n(altitude_m, mach);
  if (power < 50.0) {
    const double idle = p.thrust_idle_n(altitude_m, mach);
    return idle + (mil - idle) * power / 50.0;
  }
  const double max = p.thrust_max_n(altitude_m, mach);
  return mil + (max - mil) * (power - 50.0) / 50.0;
}

namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;
constexpr double isa_sea_level_pressure_pa = 101325.0;
constexpr double isa_sea_level_temperature_k = 288.15;
// ISA troposphere: p/p0 = (T/T0)^5.2559 and rho/rho0 = (T/T0)^4.2559.
constexpr double isa_pressure_exponent = 5.255877;
constexpr double isa_density_exponent = 4.255877;

// Mean piston speed of a four-stroke engine: two strokes per revolution.
double mean_piston_speed_mps(const ManifoldPressureEngineParams& m, double speed_radps) {
  return 2.0 * m.stroke_m * speed_radps / two_pi;
}

double manifold_model_power_w(const ManifoldPressureEngineParams& m, double throttle,
                              const AirState& air, double ram_pressure_pa, double speed_radps) {
  const double map = manifold_pressure_pa(m, throttle, air, ram_pressure_pa, speed_radps);
  const double p = air.pressure_pa;
  // Loss of volumetric efficiency from the manifold-to-exhaust pressure ratio (JSBSim,
  // after C. F. Taylor, "The Internal-Combustion Engine", eq. 6-10), gamma = 1.3.
  constexpr double gamma = 1.3;
  const double ratio = std::min(p / map, m.compression_ratio);
  const double eta_v =
      m.volumetric_efficiency * ((gamma - 1.0) / gamma + (m.compression_ratio - ratio) /
                                                             (gamma * (m.compression_ratio - 1.0)));
  const double revs_per_s = speed_radps / two_pi;
  // Intake charge at the manifold pressure and the ambient temperature.
  const double air_flow_kgps =
      m.displacement_m3 * revs_per_s / 2.0 * eta_v * air.density_kgpm3 * map / p;
  // The mixture is set for sea level: the equivalence ratio grows as the pressure falls.
  const double equivalence = 1.3 * m.mixture * isa_sea_level_pressure_pa / p;
  const double fuel_air = equivalence / 14.7;
  const double fuel_flow_kgps = air_flow_kgps * fuel_air;
  const double indicated_w =
      fuel_flow_kgps * m.mixture_efficiency(fuel_air) / m.isfc_kgpj - m.static_friction_w;
  const double pumping_mep = (map - p) * m.volumetric_efficiency;
  const double friction_mep =
      -(m.dynamic_fmep_pa_per_mps * mean_piston_speed_mps(m, speed_radps) + m.static_fmep_pa);
  return indicated_w + (pumping_mep + friction_mep) * m.displacement_m3 * revs_per_s / 2.0;
}

double clean_throttle(double throttle) {
  return std::isfinite(throttle) ? std::clamp(throttle, 0.0, 1.0) : 0.0;
}

}  // namespace

void calibrate_intake(ManifoldPressureEngineParams& m, double rated_speed_radps) {
  const double ze_rated =
      m.peak_mean_piston_speed_mps / mean_piston_speed_mps(m, rated_speed_radps);
  m.airbox_impedance =
      manifold_reference_pressure_pa * ze_rated / m.max_manifold_pressure_pa - ze_rated;
  const double ze_idle =
      m.peak_mean_piston_speed_mps / mean_piston_speed_mps(m, m.idle_speed_radps);
  m.throttle_impedance =
      ze_idle * (manifold_reference_pressure_pa / m.min_manifold_pressure_pa - 1.0) -
      m.airbox_impedance;
}

double manifold_pressure_pa(const ManifoldPressureEngineParams& m, double throttle,
                            const AirState& air, double ram_pressure_pa, double speed_radps) {
  const double closed = 1.0 - clean_throttle(throttle);
  const double s = mean_piston_speed_mps(m, std::max(speed_radps, 1e-9));
  const double ze = m.peak_mean_piston_speed_mps / s;
  const double p_ram = air.pressure_pa + m.ram_air_factor * ram_pressure_pa;
  return p_ram * ze / (ze + m.airbox_impedance + closed * closed * m.throttle_impedance);
}

AirState isa_air_of_density(double density) {
  AirState air;
  const double sigma = std::max(density, 1e-6) / sea_level_density_kgpm3;
  const double theta = std::pow(sigma, 1.0 / isa_density_exponent);
  air.density_kgpm3 = density;
  air.temperature_k = isa_sea_level_temperature_k * theta;
  air.pressure_pa = isa_sea_level_pressure_pa * std::pow(theta, isa_pressure_exponent);
  return air;
}

namespace {

// The constant-torque engine needs only the density; spare it the two powers.
AirState air_for(const PistonEngineParams& p, double density) {
  if (p.manifold) return isa_air_of_density(density);
  AirState air;
  air.density_kgpm3 = density;
  return air;
}

}  // namespace

double piston_shaft_power_w(const PistonEngineParams& p, double throttle, const AirState& air,
                            double axial_speed_mps, double speed_radps) {
  const double omega = std::max(0.0, speed_radps);
  if (p.manifold) {
    const double ram = 0.5 * air.density_kgpm3 * axial_speed_mps * axial_speed_mps;
    return manifold_model_power_w(*p.manifold, throttle, air, ram, omega);
  }
  const double t = p.min_throttle + (1.0 - p.min_throttle) * clean_throttle(throttle);
  const double sigma = air.density_kgpm3 / sea_level_density_kgpm3;
  const double altitude_factor = std::max(0.0, sigma - (1.0 - sigma) / 7.55);  // Gagg-Ferrar
  return p.max_power_w * t * altitude_factor * omega / p.rated_speed_radps;
}

double piston_shaft_power_w(const PistonEngineParams& p, double throttle, double density,
                            double speed_radps) {
  return piston_shaft_power_w(p, throttle, air_for(p, density), 0.0, speed_radps);
}

PropellerOutput piston_propeller(const PistonEngineParams& p, double throttle, const AirState& air,
                                 double axial_speed_mps, double speed_radps) {
  const PropellerParams& prop = p.propeller;
  PropellerOutput out;
  const double omega = std::max(0.0, speed_radps);
  const double n = omega / two_pi;  // rev/s
  const double d = prop.diameter_m;
  const double density = air.density_kgpm3;
  // Below 0.1 rev/s the advance ratio is meaningless; the forces, scaled by n^2, vanish.
  out.advance_ratio = axial_speed_mps / (std::max(n, 0.1) * d);
  const double ct = prop.thrust_coefficient(out.advance_ratio);
  const double cp = prop.power_coefficient(out.advance_ratio);
  const double d2 = d * d;
  out.thrust_n = ct * density * n * n * d2 * d2;
  out.propeller_torque_nm = cp * density * n * n * d2 * d2 * d / two_pi;
  if (p.manifold) {
    // Below the idle speed the torque stays at its idle value (JSBSim's engine would stop
    // there; this one keeps turning, as if the starter held it).
    const double w = std::max(omega, p.manifold->idle_speed_radps);
    out.engine_torque_nm = piston_shaft_power_w(p, throttle, air, axial_speed_mps, w) / w;
  } else {
    // Constant-torque engine: P / omega, well defined down to omega = 0.
    out.engine_torque_nm =
        piston_shaft_power_w(p, throttle, air, axial_speed_mps, p.rated_speed_radps) /
        p.rated_speed_radps;
  }
  out.speed_rate_radps2 = (out.engine_torque_nm - out.propeller_torque_nm) / prop.inertia_kgm2;
  if (speed_radps <= 0.0 && out.speed_rate_radps2 < 0.0) out.speed_rate_radps2 = 0.0;
  return out;
}

PropellerOutput piston_propeller(const PistonEngineParams& p, double throttle, double density,
                                 double axial_speed_mps, double speed_radps) {
  return piston_propeller(p, throttle, air_for(p, density), axial_speed_mps, speed_radps);
}

ThrustLine read_thrust_line(const YamlMap& line) {
  ThrustLine t;
  t.position_m = reference_point(line, "position_m");
  const double pitch = line.in_range("pitch_angle_deg", -90.0, 90.0) * units::deg;
  const double yaw = line.in_range("yaw_angle_deg", -90.0, 90.0) * units::deg;
  // Thrust pitched up by `pitch` (towards -z) and yawed right by `yaw`.
  t.direction_b = Eigen::Vector3d(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                  -std::sin(pitch));
  line.finish();
  return t;
}

namespace {

Table read_thrust_table(const YamlMap& m, OutOfRange oor) {
  std::vector<double> alt;
  if (m.has("altitude_ft")) {
    alt = m.numbers("altitude_ft");
    for (double& a : alt) a *= units::ft;
  } else {
    alt = m.numbers("altitude_m");
  }
  const std::string alt_key = m.has("altitude_ft") ? "altitude_ft" : "altitude_m";
  std::string problem = breakpoint_problem(alt);
  if (!problem.empty()) m.fail(alt_key, problem);
  std::vector<double> mach = m.numbers("mach");
  problem = breakpoint_problem(mach);
  if (!problem.empty()) m.fail("mach", problem);
  const bool lbf = m.has("thrust_lbf");
  std::vector<double> values = read_table_values(m, lbf ? "thrust_lbf" : "thrust_n",
                                                 {alt.size(), mach.size()}, lbf ? units::lbf : 1.0);
  m.finish();
  return Table({TableAxis{std::move(alt), oor}, TableAxis{std::move(mach), oor}},
               std::move(values));
}

JetEngineParams read_jet(const YamlMap& e) {
  JetEngineParams p;
  p.name = e.get<std::string>("name");
  p.thrust_line = read_thrust_line(e.map("thrust_line"));
  const auto h = e.array<3>("rotor_momentum_kgm2ps");
  p.rotor_momentum_b_kgm2ps = Eigen::Vector3d(h[0], h[1], h[2]);
  const YamlMap gearing = e.map("power_gearing");
  p.power_gearing = read_curve(gearing, "throttle", "power_percent");
  gearing.finish();
  const auto lag = e.get<std::string>("power_lag");
  if (lag != "stevens-lewis") e.fail("power_lag", "the only power lag law is 'stevens-lewis'");
  const YamlMap thrust = e.map("thrust");
  const OutOfRange oor = read_out_of_range(thrust, OutOfRange::clamp);
  p.thrust_idle_n = read_thrust_table(thrust.map("idle"), oor);
  p.thrust_mil_n = read_thrust_table(thrust.map("mil"), oor);
  p.thrust_max_n = read_thrust_table(thrust.map("max"), oor);
  thrust.finish();
  return p;
}

// JSBSim's engine-file units, converted here once.
constexpr double inhg_pa = 3386.389;  // Pa per inch of mercury (0 deg C)
constexpr double hp_w = 745.69987;    // W per mechanical horsepower
constexpr double lb_per_hp_h_kgpj = units::lbm / (hp_w * 3600.0);

ManifoldPressureEngineParams read_manifold_engine(const YamlMap& m, double rated_speed_radps) {
  ManifoldPressureEngineParams out;
  const double in3 = units::inch * units::inch * units::inch;
  out.displacement_m3 = m.positive("displacement_in3") * in3;
  out.stroke_m = m.positive("stroke_in") * units::inch;
  out.compression_ratio = m.in_range("compression_ratio", 1.5, 30.0);
  out.volumetric_efficiency = m.in_range("volumetric_efficiency", 0.1, 1.5);
  out.isfc_kgpj = m.positive("bsfc_lb_per_hp_h") * lb_per_hp_h_kgpj;
  out.max_manifold_pressure_pa = m.in_range("max_manifold_pressure_inhg", 1.0, 29.9) * inhg_pa;
  out.min_manifold_pressure_pa = m.in_range("min_manifold_pressure_inhg", 0.1, 29.9) * inhg_pa;
  if (out.min_manifold_pressure_pa >= out.max_manifold_pressure_pa) {
    m.fail("min_manifold_pressure_inhg", "must be below max_manifold_pressure_inhg");
  }
  out.idle_speed_radps = m.positive("idle_rpm") * two_pi / 60.0;
  if (out.idle_speed_radps >= rated_speed_radps) m.fail("idle_rpm", "must be below rated_rpm");
  out.peak_mean_piston_speed_mps = m.positive("peak_mean_piston_speed_fps") * units::ft;
  out.static_fmep_pa = m.non_negative("static_fmep_pa");
  out.dynamic_fmep_pa_per_mps = m.non_negative("dynamic_fmep_pa_per_mps");
  out.static_friction_w = m.non_negative("static_friction_hp") * hp_w;
  out.ram_air_factor = m.in_range("ram_air_factor", 0.0, 1.0);
  out.mixture = m.in_range("mixture", 0.0, 2.0);
  const YamlMap eff = m.map("mixture_efficiency");
  out.mixture_efficiency = read_curve(eff, "fuel_air_ratio", "efficiency");
  eff.finish();
  m.finish();
  calibrate_intake(out, rated_speed_radps);
  if (!(out.airbox_impedance >= 0.0) || !(out.throttle_impedance > 0.0)) {
    m.fail("max_manifold_pressure_inhg",
           "the manifold pressures, speeds and peak piston speed give a negative intake "
           "impedance");
  }
  return out;
}

PistonEngineParams read_piston(const YamlMap& e) {
  PistonEngineParams p;
  p.name = e.get<std::string>("name");
  p.thrust_line = read_thrust_line(e.map("thrust_line"));
  p.rated_speed_radps = e.positive("rated_rpm") * two_pi / 60.0;
  if (e.has("manifold_pressure_engine")) {
    p.manifold = read_manifold_engine(e.map("manifold_pressure_engine"), p.rated_speed_radps);
  } else {
    p.max_power_w = e.positive("max_power_w");
    p.min_throttle = e.in_range("min_throttle", 0.0, 1.0);
  }
  const YamlMap prop = e.map("propeller");
  p.propeller.diameter_m = prop.positive("diameter_m");
  p.propeller.inertia_kgm2 = prop.positive("inertia_kgm2");
  const double sense = prop.get<double>("sense");
  if (sense != 1.0 && sense != -1.0) {
    prop.fail("sense", "must be 1 (clockwise seen from behind) or -1");
  }
  p.propeller.sense = sense;
  p.propeller.thrust_coefficient = read_curve(prop, "advance_ratio", "thrust_coefficient");
  p.propeller.power_coefficient = read_curve(prop, "advance_ratio", "power_coefficient");
  prop.finish();
  return p;
}

}  // namespace

PropulsionParams read_propulsion_params(const YamlMap& propulsion) {
  PropulsionParams out;
  const YamlList engines = propulsion.list("engines");
  if (engines.size() > max_engines) {
    propulsion.fail("engines", "at most " + std::to_string(max_engines) + " engines");
  }
  for (std::size_t i = 0; i < engines.size(); ++i) {
    const YamlMap e = engines.map(i);
    const auto type = e.get<std::string>("type");
    if (type == "jet") {
      out.jets.push_back(read_jet(e));
    } else if (type == "piston") {
      out.pistons.push_back(read_piston(e));
    } else {
      e.fail("type", "must be 'jet' or 'piston' (got '" + type + "')");
    }
    e.finish();
  }
  propulsion.finish();
  return out;
}

}  // namespace aw::aircraft
