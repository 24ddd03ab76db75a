// Engines: a jet from thrust tables with the Stevens & Lewis power lag, and a piston
// engine driving a fixed-pitch propeller.
//
// Jet (Stevens & Lewis 3rd ed., sec. 3.5, appendix A):
//   P_c = gearing(throttle) [%];  dP/dt = k (P_target - P), k and P_target per the
//   textbook's rules (5 1/s above 50 %, 1/tau(dP) below, tau from rtau);
//   T = idle + (mil - idle) P/50 for P < 50, mil + (max - mil)(P - 50)/50 above,
//   each table over (altitude, Mach). Units: N, m, percent.
// Propeller (McCormick, "Aerodynamics, Aeronautics and Flight Mechanics", ch. 6):
//   J = V_axial / (n D),  T = C_T(J) rho n^2 D^4,  Q_prop = C_P(J) rho n^2 D^5 / (2 pi),
//   I dOmega/dt = Q_engine - Q_prop, Q_engine = P_shaft / omega.
// Piston shaft power, one of two models:
//   constant torque: P = P_max (t_min + (1 - t_min) throttle) (sigma - (1 - sigma)/7.55)
//                    omega / omega_rated   (Gagg-Ferrar altitude correction);
//   manifold pressure (JSBSim FGPiston, naturally aspirated, fixed mixture), with mean
//   piston speed S = stroke omega / pi and the intake as impedances in series:
//     MAP = p_ram Ze / (Ze + Z_airbox + (1 - throttle)^2 Z_throttle),  Ze = S_peak / S,
//       Z_airbox so that MAP = MAP_max at the rated speed, full throttle, p = 101320.73 Pa;
//       Z_throttle so that MAP = MAP_min at the idle speed, closed throttle;
//     eta_v = 0.85 [(g - 1)/g + (CR - p/MAP) / (g (CR - 1))],  g = 1.3;
//     m_air = V_d (omega / 4 pi) eta_v rho MAP / p;  phi = 1.3 mixture 101325 / p;
//     m_fuel = m_air phi / 14.7;  P_ind = m_fuel eta_mix(m_fuel / m_air) / ISFC - P_sf;
//     P = P_ind + (PMEP + FMEP) V_d omega / (4 pi),  PMEP = 0.85 (MAP - p),
//       FMEP = -(FMEP_dyn S + FMEP_static).
//   Below the idle speed the engine torque is held at its idle-speed value.
//   The airframe feels the thrust along the thrust line, the reaction of the engine torque
//   (-Q_engine about the spin axis) and the rotor's angular momentum I omega (gyroscopic
//   term of thesis eq. 6.16). SI: N, N m, W, Pa, rad/s, kg m^2, kg/s, kg/J.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "aircraft/force_model.hpp"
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

// JSBSim FGPiston's naturally aspirated four-stroke engine; names follow its XML keys.
struct ManifoldPressureEngineParams {
  double displacement_m3 = 0.0;
  double stroke_m = 0.0;
  double compression_ratio = 8.5;
  double volumetric_efficiency = 0.85;
  double isfc_kgpj = 0.0;                 // indicated specific fuel consumption (JSBSim 'bsfc')
  double min_manifold_pressure_pa = 0.0;  // closed throttle at the idle speed
  double max_manifold_pressure_pa = 0.0;  // full throttle at the rated speed
  double idle_speed_radps = 0.0;
  double peak_mean_piston_speed_mps = 0.0;
  double static_fmep_pa = 0.0;
  double dynamic_fmep_pa_per_mps = 0.0;  // per m/s of mean piston speed
  double static_friction_w = 0.0;
  double ram_air_factor = 1.0;  // share of the dynamic pressure recovered in the intake
  double mixture = 1.0;         // JSBSim mixture-cmd-norm, held fixed
  Table mixture_efficiency{{TableAxis{{0.0, 1.0}, OutOfRange::clamp}}, {1.0, 1.0}};
  // Derived once from the calibration points above (dimensionless impedances).
  double airbox_impedance = 0.0;
  double throttle_impedance = 0.0;
};

// JSBSim's reference pressure for the manifold calibration, Pa.
inline constexpr double manifold_reference_pressure_pa = 101320.73;

// Fills the two impedances from the calibration points (call after setting the rest).
void calibrate_intake(ManifoldPressureEngineParams& m, double rated_speed_radps);

struct PistonEngineParams {
  std::string name;
  ThrustLine thrust_line;
  double max_power_w = 1.0;  // constant-torque model only
  double rated_speed_radps = 1.0;
  double min_throttle = 0.0;  // constant-torque model: power fraction at closed throttle
  std::optional<ManifoldPressureEngineParams> manifold;  // set: the manifold-pressure model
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

// Manifold absolute pressure of the manifold-pressure model, Pa.
double manifold_pressure_pa(const ManifoldPressureEngineParams& m, double throttle,
                            const AirState& air, double ram_pressure_pa, double speed_radps);

// Shaft power at a given speed. The AirState form is the model; the density-only form
// takes the pressure from density by the ISA troposphere's p/p0 = sigma^1.235.
double piston_shaft_power_w(const PistonEngineParams& p, double throttle, const AirState& air,
                            double axial_speed_mps, double speed_radps);
double piston_shaft_power_w(const PistonEngineParams& p, double throttle, double density_kgpm3,
                            double speed_radps);
PropellerOutput piston_propeller(const PistonEngineParams& p, double throttle, const AirState& air,
                                 double axial_speed_mps, double speed_radps);
PropellerOutput piston_propeller(const PistonEngineParams& p, double throttle, double density_kgpm3,
                                 double axial_speed_mps, double speed_radps);

// ISA troposphere air (pressure and temperature) of a given density.
AirState isa_air_of_density(double density_kgpm3);

inline constexpr std::size_t max_engines = 4;

struct PropulsionParams {
  std::vector<JetEngineParams> jets;
  std::vector<PistonEngineParams> pistons;
};

// Reads `propulsion: {engines: [...]}`, at most max_engines, each `type: jet | piston`.
PropulsionParams read_propulsion_params(const YamlMap& propulsion);
ThrustLine read_thrust_line(const YamlMap& line);

}  // namespace aw::aircraft
