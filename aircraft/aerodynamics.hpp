// Aerodynamic coefficient build-up from data, and the wrench it gives about the CG.
//
//   C_k = sum_i prod_j factor_ij            (each coefficient a sum of terms, each a
//                                            product of factors read from the data file)
//   F = qbar S (C_1, C_2, C_3) in the force axes, rotated to body axes:
//       body (CX, CY, CZ); wind or stability: F_b = -CD qS x_a + CY qS y_a - CL qS z_a
//   M_ref = qbar S (b Cl, c Cm, b Cn) in body or stability axes, about the aerodynamic
//   reference point; at the CG  M_cg = M_ref + (p_ref - p_cg) x F   (thesis eq. 6.20)
//   qbar = rho V^2 / 2, normalised rates p b/2V, q c/2V, r b/2V, alpha-dot c/2V.
//
// Axes: body x nose, y right wing, z down; wind axes per Stevens & Lewis eq. 2.3-2
// (x_w along the air-relative velocity). SI throughout; variables that a table is written
// in degrees over carry the suffix _deg (alpha_deg), the others are SI (alpha_rad).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aircraft/tables.hpp"
#include "common/yaml_reader.hpp"

namespace aw::aircraft {

// The variables a factor may use. Angles in both radians and degrees so that tables keep
// the breakpoints of their source.
enum class AeroVariable : std::size_t {
  alpha_rad,
  alpha_deg,
  beta_rad,
  beta_deg,
  abs_beta_rad,
  abs_beta_deg,
  alpha_dot_hat,  // alpha-dot c / 2V
  p_hat,          // p b / 2V
  q_hat,          // q c / 2V
  r_hat,          // r b / 2V
  elevator_rad,
  elevator_deg,
  aileron_rad,
  aileron_deg,
  rudder_rad,
  rudder_deg,
  flaps_rad,
  flaps_deg,
  mach,
  altitude_m,
  height_agl_m,
  height_agl_over_span,  // ground effect: aerodynamic reference point's height / span
  count
};
inline constexpr std::size_t aero_variable_count = static_cast<std::size_t>(AeroVariable::count);

// The variable of a name as written in data files ("alpha_deg"); false when unknown.
bool aero_variable_from_name(const std::string& name, AeroVariable& out);
std::string aero_variable_names();  // "alpha_rad, alpha_deg, ..." for error messages

struct AeroInputs {
  std::array<double, aero_variable_count> values{};
  double operator[](AeroVariable v) const { return values[static_cast<std::size_t>(v)]; }
  double& operator[](AeroVariable v) { return values[static_cast<std::size_t>(v)]; }
};

struct AeroFactor {
  enum class Kind { constant, variable, abs, sign, polynomial, table };
  Kind kind = Kind::constant;
  double constant = 1.0;
  AeroVariable variable = AeroVariable::alpha_rad;
  std::vector<double> polynomial;  // ascending powers: c0 + c1 x + c2 x^2 ...
  std::vector<AeroVariable> table_variables;
  std::shared_ptr<const Table> table;
};

struct AeroTerm {
  std::string name;
  std::vector<AeroFactor> factors;
};

enum class ForceAxes { body, stability, wind };
enum class MomentAxes { body, stability };

struct ReferenceGeometry {
  double wing_area_m2 = 1.0;
  double span_m = 1.0;
  double chord_m = 1.0;
  Eigen::Vector3d aero_reference_m = Eigen::Vector3d::Zero();  // aircraft reference frame
  // Leading edge of the mean aerodynamic chord, aircraft reference frame: where a CG
  // position given as a fraction of the MAC is measured from (x aft of it is negative).
  std::optional<Eigen::Vector3d> mac_leading_edge_m;
};

struct AeroParams {
  ReferenceGeometry reference;
  ForceAxes force_axes = ForceAxes::body;
  MomentAxes moment_axes = MomentAxes::body;
  // Force coefficients in force_axes order (CX CY CZ, or CD CY CL), then Cl Cm Cn.
  std::array<std::vector<AeroTerm>, 6> coefficients;
  // Alpha-dot is estimated as (alpha - alpha_f) / tau from a first-order filter state.
  double alpha_dot_time_constant_s = 0.05;
  bool uses(AeroVariable v) const;
};

struct AeroCoefficients {
  std::array<double, 6> c{};  // as AeroParams::coefficients
};

// Air-data angles from the air-relative velocity (body axes): alpha = atan2(w, u),
// beta = asin(v / V); both zero when V is zero.
struct AirAngles {
  double speed_mps = 0.0;
  double alpha_rad = 0.0;
  double beta_rad = 0.0;
};
AirAngles air_angles(const Eigen::Vector3d& v_air_b_mps);

double evaluate_term(const AeroTerm& term, const AeroInputs& in);
AeroCoefficients evaluate_coefficients(const AeroParams& p, const AeroInputs& in);

struct AeroWrench {
  Eigen::Vector3d force_b_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_ref_b_nm = Eigen::Vector3d::Zero();  // about the reference point
};
// Forces and moments in body axes from coefficients, dynamic pressure and air angles.
AeroWrench aero_wrench(const AeroParams& p, const AeroCoefficients& c, double qbar_pa,
                       double alpha_rad, double beta_rad);

// Thesis eq. 6.20: moment about the CG of a force acting at a point (positions in the
// aircraft reference frame).
inline Eigen::Vector3d moment_about_cg(const Eigen::Vector3d& moment_at_point,
                                       const Eigen::Vector3d& force_b,
                                       const Eigen::Vector3d& point_m,
                                       const Eigen::Vector3d& cg_m) {
  return moment_at_point + (point_m - cg_m).cross(force_b);
}

// Reads `reference` (the root's section) and `aerodynamics`; names file, key and line on
// any error (unknown variable, bad table, wrong shape).
ReferenceGeometry read_reference_geometry(const YamlMap& reference);
AeroParams read_aero_params(const YamlMap& aerodynamics, const ReferenceGeometry& reference);

}  // namespace aw::aircraft
