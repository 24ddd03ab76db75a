// Engines: a jet from thrust tables with the Stevens & Lewis power lag, and a piston
// engine driving a fixed-pitch propeller.
//
// Jet (Stevens & Lewis 3rd ed., sec. 3.5, appendix A):
//   P_c = gearing(throttle) [%];  dP/dt = k (P_target - P), k and P_target per the
//   textbook's rules (5 1/s above 50 %, 1/tau(dP) below, tau from rtau);
//   T = idle + (mil - idle) P/50 for P < 50, mil + (max - mil)(P - 50)/50 above,
//   each table over (altitude, Mach). Units: N, m, percent.
// Piston + propeller (McCormick, "Aerodynamics, Aeronautics and Flight Mechanics", ch. 6):
//   J = V_axial / (n D),  T = C_T(J) rho n^2 D^4,  Q_prop = C_P(J) rho n^2 D^5 / (2 pi),
//   shaft power P = P_max * (t_min + (1 - t_min) throttle) * (sigma - (1 - sigma)/7.55)
//                   * omega / omega_rated  (constant-torque engine, Gagg-Ferrar altitude
//                   correction), I dOmega/dt = P/omega - Q_prop.
//   The airframe feels the thrust along the thrust line, the reaction of the engine torque
//   (-Q_engine about the spin axis) and the rotor's angular momentum I omega (gyroscopic
//   term of thesis eq. 6.16). SI: N, N m, rad/s, kg m^2.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "aircraft/tables.hpp"
#include "common/yaml_reader.hpp"

namespace aw::aircraft {

struct ThrustLine {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();    // aircraft reference frame
  Eigen::Vector3d direction_b = Eigen::Vector3d::UnitX();  // unit vector, body axes
};

struct JetEngineParams {
  std::string name;
  ThrustLine thrust_line;
  Eigen::Vector3d rotor_momentum_b_kgm2ps = Eigen::Vector3d::Zero();
  Table power_gearing{{TableAxis{{0.0, 1.0}, OutOfRange::clamp}}, {0.0, 100.0}};  // %
  Table thrust_idle_n{{TableAxis{{0.0, 1.0}, OutOfRange::clamp}}, {0.0, 0.0}};    // (alt m, Mach)
  Table thrust_mil_n = thrust_idle_n;
  Table thrust_max_n = thrust_idle_n;
};

// Textbook 'tgear', 'rtau' and 'pdot'.
double jet_commanded_power_percent(const JetEngineParams& p, double throttle);
double stevens_lewis_rtau(double power_error_percent);
double stevens_lewis_power_rate(double power_percent, double commanded_percent);
double jet_thrust_n(const JetEngineParams& p, double power_percent, double altitude_m, double mach);

struct PropellerParams {
  double diameter_m = 1.0;
  double inertia_kgm2 = 1.0;  // propeller + engine rotating parts about the shaft
  double sense = 1.0;         // +1: clockwise seen from behind (momentum along +thrust axis)
  Table thrust_coefficient{{TableAxis{{0.0, 1.0}, OutOfRange::clamp}}, {0.0, 0.0}};  // C_T(J)
  Table power_coefficient{{TableAxis{{0.0, 1.0}, OutOfRange::clamp}}, {0.0, 0.0}};   // C_P(J)
};

struct PistonEngineParams {
  std::string name;
  ThrustLine thrust_line;
  double max_power_w = 1.0;
  double rated_speed_radps = 1.0;
  double min_throttle = 0.0;  // power fraction at closed throttle (idle)
  PropellerParams propeller;
};

struct PropellerState {
  double speed_radps = 0.0;
};

struct PropellerOutput {
  double thrust_n = 0.0;
  double engine_torque_nm = 0.0;
  double propeller_torque_nm = 0.0;
  double speed_rate_radps2 = 0.0;
  double advance_ratio = 0.0;
};

// Sea-level standard density, the reference of the altitude power correction.
inline constexpr double sea_level_density_kgpm3 = 1.225;

double piston_shaft_power_w(const PistonEngineParams& p, double throttle, double density_kgpm3,
                            double speed_radps);
PropellerOutput piston_propeller(const PistonEngineParams& p, double throttle, double density_kgpm3,
                                 double axial_speed_mps, double speed_radps);

inline constexpr std::size_t max_engines = 4;

struct PropulsionParams {
  std::vector<JetEngineParams> jets;
  std::vector<PistonEngineParams> pistons;
};

// Reads `propulsion: {engines: [...]}`, at most max_engines, each `type: jet | piston`.
PropulsionParams read_propulsion_params(const YamlMap& propulsion);
ThrustLine read_thrust_line(const YamlMap& line);

}  // namespace aw::aircraft
