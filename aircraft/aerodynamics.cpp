#include "aircraft/aerodynamics.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "aircraft/reference_point.hpp"

namespace aw::aircraft {

namespace {

constexpr std::array<std::pair<const char*, AeroVariable>, aero_variable_count> variable_names{{
    {"alpha_rad", AeroVariable::alpha_rad},
    {"alpha_deg", AeroVariable::alpha_deg},
    {"beta_rad", AeroVariable::beta_rad},
    {"beta_deg", AeroVariable::beta_deg},
    {"abs_beta_rad", AeroVariable::abs_beta_rad},
    {"abs_beta_deg", AeroVariable::abs_beta_deg},
    {"alpha_dot_hat", AeroVariable::alpha_dot_hat},
    {"p_hat", AeroVariable::p_hat},
    {"q_hat", AeroVariable::q_hat},
    {"r_hat", AeroVariable::r_hat},
    {"elevator_rad", AeroVariable::elevator_rad},
    {"elevator_deg", AeroVariable::elevator_deg},
    {"aileron_rad", AeroVariable::aileron_rad},
    {"aileron_deg", AeroVariable::aileron_deg},
    {"rudder_rad", AeroVariable::rudder_rad},
    {"rudder_deg", AeroVariable::rudder_deg},
    {"flaps_rad", AeroVariable::flaps_rad},
    {"flaps_deg", AeroVariable::flaps_deg},
    {"mach", AeroVariable::mach},
    {"altitude_m", AeroVariable::altitude_m},
    {"height_agl_m", AeroVariable::height_agl_m},
    {"height_agl_over_span", AeroVariable::height_agl_over_span},
}};

AeroVariable read_variable(const YamlMap& map, const std::string& key) {
  const auto name = map.get<std::string>(key);
  AeroVariable v{};
  if (!aero_variable_from_name(name, v)) {
    map.fail(key, "unknown variable '" + name + "' (known: " + aero_variable_names() + ")");
  }
  return v;
}

AeroFactor read_table_factor(const YamlMap& t) {
  AeroFactor f;
  f.kind = AeroFactor::Kind::table;
  const OutOfRange oor = read_out_of_range(t, OutOfRange::clamp);
  const YamlList axes_list = t.list("axes");
  if (axes_list.size() < 1 || axes_list.size() > Table::max_dimensions) {
    t.fail("axes", "a table has one to three axes (got " + std::to_string(axes_list.size()) + ")");
  }
  std::vector<TableAxis> axes;
  std::vector<std::size_t> sizes;
  for (std::size_t i = 0; i < axes_list.size(); ++i) {
    const YamlMap axis = axes_list.map(i);
    f.table_variables.push_back(read_variable(axis, "variable"));
    std::vector<double> b = axis.numbers("breakpoints");
    const std::string problem = breakpoint_problem(b);
    if (!problem.empty()) axis.fail("breakpoints", problem);
    sizes.push_back(b.size());
    axes.push_back(TableAxis{std::move(b), oor});
    axis.finish();
  }
  std::vector<double> values = read_table_values(t, "values", sizes);
  t.finish();
  f.table = std::make_shared<const Table>(std::move(axes), std::move(values));
  return f;
}

AeroFactor read_factor(const YamlMap& m) {
  AeroFactor f;
  int kinds = 0;
  if (m.has("constant")) {
    f.kind = AeroFactor::Kind::constant;
    f.constant = m.get<double>("constant");
    ++kinds;
  }
  if (m.has("variable")) {
    f.kind = AeroFactor::Kind::variable;
    f.variable = read_variable(m, "variable");
    ++kinds;
  }
  if (m.has("abs")) {
    f.kind = AeroFactor::Kind::abs;
    f.variable = read_variable(m, "abs");
    ++kinds;
  }
  if (m.has("sign")) {
    f.kind = AeroFactor::Kind::sign;
    f.variable = read_variable(m, "sign");
    ++kinds;
  }
  if (m.has("polynomial")) {
    f.kind = AeroFactor::Kind::polynomial;
    f.variable = read_variable(m, "polynomial");
    f.polynomial = m.numbers("coefficients");
    if (f.polynomial.empty()) m.fail("coefficients", "a polynomial needs at least one coefficient");
    ++kinds;
  }
  if (m.has("table")) {
    f = read_table_factor(m.map("table"));
    ++kinds;
  }
  if (kinds != 1) {
    m.fail(
        "a factor is exactly one of: constant, variable, abs, sign, polynomial (with "
        "coefficients), table");
  }
  m.finish();
  return f;
}

std::vector<AeroTerm> read_terms(const YamlList& list) {
  std::vector<AeroTerm> terms;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YamlMap t = list.map(i);
    AeroTerm term;
    term.name = t.get<std::string>("name");
    const YamlList factors = t.list("factors");
    if (factors.size() == 0) t.fail("factors", "a term needs at least one factor");
    for (std::size_t j = 0; j < factors.size(); ++j)
      term.factors.push_back(read_factor(factors.map(j)));
    t.finish();
    terms.push_back(std::move(term));
  }
  return terms;
}

double sign_of(double x) {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

}  // namespace

bool aero_variable_from_name(const std::string& name, AeroVariable& out) {
  for (const auto& [n, v] : variable_names) {
    if (name == n) {
      out = v;
      return true;
    }
  }
  return false;
}

std::string aero_variable_names() {
  std::string s;
  for (const auto& [n, v] : variable_names) {
    if (!s.empty()) s += ", ";
    s += n;
  }
  return s;
}

bool AeroParams::uses(AeroVariable v) const {
  for (const auto& coefficient : coefficients) {
    for (const AeroTerm& term : coefficient) {
      for (const AeroFactor& f : term.factors) {
        if (f.kind == AeroFactor::Kind::table) {
          for (AeroVariable tv : f.table_variables) {
            if (tv == v) return true;
          }
        } else if (f.kind != AeroFactor::Kind::constant && f.variable == v) {
          return true;
        }
      }
    }
  }
  return false;
}

AirAngles air_angles(const Eigen::Vector3d& v_air_b_mps) {
  AirAngles a;
  a.speed_mps = v_air_b_mps.norm();
  if (a.speed_mps > 0.0) {
    a.alpha_rad = std::atan2(v_air_b_mps.z(), v_air_b_mps.x());
    a.beta_rad = std::asin(std::clamp(v_air_b_mps.y() / a.speed_mps, -1.0, 1.0));
  }
  return a;
}

double evaluate_term(const AeroTerm& term, const AeroInputs& in) {
  double product = 1.0;
  for (const AeroFactor& f : term.factors) {
    switch (f.kind) {
      case AeroFactor::Kind::constant: product *= f.constant; break;
      case AeroFactor::Kind::variable: product *= in[f.variable]; break;
      case AeroFactor::Kind::abs: product *= std::abs(in[f.variable]); break;
      case AeroFactor::Kind::sign: product *= sign_of(in[f.variable]); break;
      case AeroFactor::Kind::polynomial: {
        const double x = in[f.variable];
        double sum = 0.0;
        for (std::size_t k = f.polynomial.size(); k-- > 0;) sum = sum * x + f.polynomial[k];
        product *= sum;
        break;
      }
      case AeroFactor::Kind::table: {
        std::array<double, Table::max_dimensions> x{};
        for (std::size_t k = 0; k < f.table_variables.size(); ++k) x[k] = in[f.table_variables[k]];
        product *= f.table->lookup(x.data());
        break;
      }
    }
  }
  return product;
}

AeroCoefficients evaluate_coefficients(const AeroParams& p, const AeroInputs& in) {
  AeroCoefficients out;
  for (std::size_t k = 0; k < 6; ++k) {
    double sum = 0.0;
    for (const AeroTerm& term : p.coefficients[k]) sum += evaluate_term(term, in);
    out.c[k] = sum;
  }
  return out;
}

AeroWrench aero_wrench(const AeroParams& p, const AeroCoefficients& c, double qbar_pa,
                       double alpha_rad, double beta_rad) {
  const double qs = qbar_pa * p.reference.wing_area_m2;
  const double ca = std::cos(alpha_rad);
  const double sa = std::sin(alpha_rad);
  AeroWrench w;
  switch (p.force_axes) {
    case ForceAxes::body: w.force_b_n = qs * Eigen::Vector3d(c.c[0], c.c[1], c.c[2]); break;
    case ForceAxes::stability: {
      const Eigen::Vector3d xs(ca, 0.0, sa);
      const Eigen::Vector3d zs(-sa, 0.0, ca);
      w.force_b_n = qs * (-c.c[0] * xs + c.c[1] * Eigen::Vector3d::UnitY() - c.c[2] * zs);
      break;
    }
    case ForceAxes::wind: {
      const double cb = std::cos(beta_rad);
      const double sb = std::sin(beta_rad);
      // Rows of the body-to-wind rotation (Stevens & Lewis eq. 2.3-2) are the wind axes.
      const Eigen::Vector3d xw(ca * cb, sb, sa * cb);
      const Eigen::Vector3d yw(-ca * sb, cb, -sa * sb);
      const Eigen::Vector3d zw(-sa, 0.0, ca);
      w.force_b_n = qs * (-c.c[0] * xw + c.c[1] * yw - c.c[2] * zw);
      break;
    }
  }
  const Eigen::Vector3d m(qs * p.reference.span_m * c.c[3], qs * p.reference.chord_m * c.c[4],
                          qs * p.reference.span_m * c.c[5]);
  if (p.moment_axes == MomentAxes::body) {
    w.moment_ref_b_nm = m;
  } else {
    w.moment_ref_b_nm = Eigen::Vector3d(ca * m.x() - sa * m.z(), m.y(), sa * m.x() + ca * m.z());
  }
  return w;
}

ReferenceGeometry read_reference_geometry(const YamlMap& reference) {
  ReferenceGeometry g;
  // Bounds far past any aircraft (an A380: 845 m^2, 80 m span).
  g.wing_area_m2 = reference.positive("wing_area_m2", 5000.0);
  g.span_m = reference.positive("span_m", 500.0);
  g.chord_m = reference.positive("chord_m", 100.0);
  g.aero_reference_m = reference_point(reference, "aero_reference_m");
  if (reference.has("mac_leading_edge_m")) {
    g.mac_leading_edge_m = reference_point(reference, "mac_leading_edge_m");
  }
  reference.finish();
  return g;
}

AeroParams read_aero_params(const YamlMap& aerodynamics, const ReferenceGeometry& reference) {
  AeroParams p;
  p.reference = reference;
  const auto force_axes = aerodynamics.get<std::string>("force_axes");
  if (force_axes == "body") {
    p.force_axes = ForceAxes::body;
  } else if (force_axes == "stability") {
    p.force_axes = ForceAxes::stability;
  } else if (force_axes == "wind") {
    p.force_axes = ForceAxes::wind;
  } else {
    aerodynamics.fail("force_axes", "must be body, stability or wind (got '" + force_axes + "')");
  }
  const auto moment_axes = aerodynamics.get<std::string>("moment_axes");
  if (moment_axes == "body") {
    p.moment_axes = MomentAxes::body;
  } else if (moment_axes == "stability") {
    p.moment_axes = MomentAxes::stability;
  } else {
    aerodynamics.fail("moment_axes", "must be body or stability (got '" + moment_axes + "')");
  }
  if (aerodynamics.has("alpha_dot_time_constant_s")) {
    p.alpha_dot_time_constant_s = aerodynamics.in_range("alpha_dot_time_constant_s", 1e-3, 1.0);
  }
  const YamlMap coefficients = aerodynamics.map("coefficients");
  const bool body = p.force_axes == ForceAxes::body;
  const std::array<const char*, 6> names{
      body ? "CX" : "CD", "CY", body ? "CZ" : "CL", "Cl", "Cm", "Cn"};
  for (std::size_t k = 0; k < 6; ++k) {
    if (coefficients.has(names[k])) p.coefficients[k] = read_terms(coefficients.list(names[k]));
  }
  coefficients.finish();
  aerodynamics.finish();
  return p;
}

}  // namespace aw::aircraft
