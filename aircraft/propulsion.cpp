#include "aircraft/propulsion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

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

double piston_shaft_power_w(const PistonEngineParams& p, double throttle, double density,
                            double speed_radps) {
  if (!std::isfinite(throttle)) throttle = 0.0;
  const double t = p.min_throttle + (1.0 - p.min_throttle) * std::clamp(throttle, 0.0, 1.0);
  const double sigma = density / sea_level_density_kgpm3;
  const double altitude_factor = std::max(0.0, sigma - (1.0 - sigma) / 7.55);  // Gagg-Ferrar
  return p.max_power_w * t * altitude_factor * std::max(0.0, speed_radps) / p.rated_speed_radps;
}

PropellerOutput piston_propeller(const PistonEngineParams& p, double throttle, double density,
                                 double axial_speed_mps, double speed_radps) {
  const PropellerParams& prop = p.propeller;
  PropellerOutput out;
  const double omega = std::max(0.0, speed_radps);
  const double n = omega / (2.0 * std::numbers::pi);  // rev/s
  const double d = prop.diameter_m;
  // Below 0.1 rev/s the advance ratio is meaningless; the forces, scaled by n^2, vanish.
  out.advance_ratio = axial_speed_mps / (std::max(n, 0.1) * d);
  const double ct = prop.thrust_coefficient(out.advance_ratio);
  const double cp = prop.power_coefficient(out.advance_ratio);
  const double d2 = d * d;
  out.thrust_n = ct * density * n * n * d2 * d2;
  out.propeller_torque_nm = cp * density * n * n * d2 * d2 * d / (2.0 * std::numbers::pi);
  // Constant-torque engine: P / omega, well defined down to omega = 0.
  out.engine_torque_nm =
      piston_shaft_power_w(p, throttle, density, p.rated_speed_radps) / p.rated_speed_radps;
  out.speed_rate_radps2 = (out.engine_torque_nm - out.propeller_torque_nm) / prop.inertia_kgm2;
  if (speed_radps <= 0.0 && out.speed_rate_radps2 < 0.0) out.speed_rate_radps2 = 0.0;
  return out;
}

ThrustLine read_thrust_line(const YamlMap& line) {
  ThrustLine t;
  const auto pos = line.array<3>("position_m");
  t.position_m = Eigen::Vector3d(pos[0], pos[1], pos[2]);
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

PistonEngineParams read_piston(const YamlMap& e) {
  PistonEngineParams p;
  p.name = e.get<std::string>("name");
  p.thrust_line = read_thrust_line(e.map("thrust_line"));
  p.max_power_w = e.positive("max_power_w");
  p.rated_speed_radps = e.positive("rated_rpm") * 2.0 * std::numbers::pi / 60.0;
  p.min_throttle = e.in_range("min_throttle", 0.0, 1.0);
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
