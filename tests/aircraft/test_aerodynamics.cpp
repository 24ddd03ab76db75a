// Aerodynamic build-up: the F-16 data file against the textbook's tables and equations,
// computed here independently from shared/reference/f16/tables.yaml with the textbook's
// own lookup algorithm (Stevens & Lewis, appendix A); axis rotations and the moment
// transfer against their geometric meaning; bad data against clear errors.
#include "aircraft/aerodynamics.hpp"

#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "common/units.hpp"

using namespace aw::aircraft;

namespace {

const std::string f16_file = std::string(AW_SOURCE_DIR) + "/data/aircraft/f16.yaml";
const std::string f16_reference = "/work/shared/reference/f16/tables.yaml";

std::string reference_tables_path() {
  // The reference folder sits beside the repository in the shared tree; fall back to the
  // absolute path used on the development machines.
  for (const std::string& p :
       {std::string(AW_SOURCE_DIR) + "/../shared/reference/f16/tables.yaml",
        std::string(AW_SOURCE_DIR) + "/../../shared/reference/f16/tables.yaml", f16_reference}) {
    if (std::ifstream(p)) return p;
  }
  return f16_reference;
}

// The textbook's lookup: s = x / step, k = int(s) limited to [k_lo, k_hi], d = s - k,
// neighbour l = k + sign(d); index k of the table is row k - first.
struct TextbookAxis {
  double step;
  int first;  // textbook index of the first breakpoint
  int k_lo;
  int k_hi;
};
constexpr TextbookAxis alpha_axis{5.0, -2, -1, 8};
constexpr TextbookAxis elevator_axis{12.0, -2, -1, 1};
constexpr TextbookAxis abs_beta_axis{5.0, 0, 1, 5};
constexpr TextbookAxis beta_axis{10.0, -3, -2, 2};

struct Cell {
  int k, l;
  double d;
};
Cell cell(const TextbookAxis& a, double x) {
  const double s = x / a.step;
  int k = static_cast<int>(s);  // Fortran INT truncates toward zero
  if (k < a.k_lo) k = a.k_lo;
  if (k > a.k_hi) k = a.k_hi;
  const double d = s - k;
  const int l = k + (d >= 0.0 ? 1 : -1);
  return {k - a.first, l - a.first, d};
}

double textbook_1d(const YAML::Node& values, double alpha) {
  const Cell c = cell(alpha_axis, alpha);
  const double t = values[c.k].as<double>();
  return t + std::abs(c.d) * (values[c.l].as<double>() - t);
}

double textbook_2d(const YAML::Node& rows, const TextbookAxis& second, double alpha, double x) {
  const Cell a = cell(alpha_axis, alpha);
  const Cell b = cell(second, x);
  auto at = [&](int i, int j) { return rows[i][j].as<double>(); };
  const double t = at(a.k, b.k);
  const double u = at(a.k, b.l);
  const double v = t + std::abs(a.d) * (at(a.l, b.k) - t);
  const double w = u + std::abs(a.d) * (at(a.l, b.l) - u);
  return v + (w - v) * std::abs(b.d);
}

struct Case {
  double alpha_deg, beta_deg, el_deg, ail_deg, rdr_deg;
  double p_hat, q_hat, r_hat;
};

// Stevens & Lewis build-up (shared/reference/f16/README.md), at the reference CG.
std::array<double, 6> textbook_coefficients(const YAML::Node& t, const Case& c) {
  const YAML::Node damp = t["damping"]["values"];
  auto d = [&](int row) { return textbook_1d(damp[row], c.alpha_deg); };
  const double cxq = d(0), cyr = d(1), cyp = d(2), czq = d(3), clr = d(4), clp = d(5), cmq = d(6),
               cnr = d(7), cnp = d(8);
  const double sgn = c.beta_deg > 0 ? 1.0 : (c.beta_deg < 0 ? -1.0 : 0.0);
  const double ab = std::abs(c.beta_deg);
  const double cx =
      textbook_2d(t["cx"]["values"], elevator_axis, c.alpha_deg, c.el_deg) + c.q_hat * cxq;
  const double cy = -0.02 * c.beta_deg + 0.021 * (c.ail_deg / 20) + 0.086 * (c.rdr_deg / 30) +
                    c.r_hat * cyr + c.p_hat * cyp;
  const double cz = textbook_1d(t["cz_alpha"]["values"], c.alpha_deg) *
                        (1 - (c.beta_deg / 57.3) * (c.beta_deg / 57.3)) -
                    0.19 * (c.el_deg / 25) + c.q_hat * czq;
  const double cl =
      sgn * textbook_2d(t["cl"]["values"], abs_beta_axis, c.alpha_deg, ab) +
      textbook_2d(t["dlda"]["values"], beta_axis, c.alpha_deg, c.beta_deg) * (c.ail_deg / 20) +
      textbook_2d(t["dldr"]["values"], beta_axis, c.alpha_deg, c.beta_deg) * (c.rdr_deg / 30) +
      c.r_hat * clr + c.p_hat * clp;
  const double cm =
      textbook_2d(t["cm"]["values"], elevator_axis, c.alpha_deg, c.el_deg) + c.q_hat * cmq;
  const double cn =
      sgn * textbook_2d(t["cn"]["values"], abs_beta_axis, c.alpha_deg, ab) +
      textbook_2d(t["dnda"]["values"], beta_axis, c.alpha_deg, c.beta_deg) * (c.ail_deg / 20) +
      textbook_2d(t["dndr"]["values"], beta_axis, c.alpha_deg, c.beta_deg) * (c.rdr_deg / 30) +
      c.r_hat * cnr + c.p_hat * cnp;
  return {cx, cy, cz, cl, cm, cn};
}

AeroInputs inputs_of(const Case& c) {
  using aw::units::deg;
  AeroInputs in;
  in[AeroVariable::alpha_deg] = c.alpha_deg;
  in[AeroVariable::alpha_rad] = c.alpha_deg * deg;
  in[AeroVariable::beta_deg] = c.beta_deg;
  in[AeroVariable::beta_rad] = c.beta_deg * deg;
  in[AeroVariable::abs_beta_deg] = std::abs(c.beta_deg);
  in[AeroVariable::abs_beta_rad] = std::abs(c.beta_deg) * deg;
  in[AeroVariable::elevator_deg] = c.el_deg;
  in[AeroVariable::elevator_rad] = c.el_deg * deg;
  in[AeroVariable::aileron_deg] = c.ail_deg;
  in[AeroVariable::aileron_rad] = c.ail_deg * deg;
  in[AeroVariable::rudder_deg] = c.rdr_deg;
  in[AeroVariable::rudder_rad] = c.rdr_deg * deg;
  in[AeroVariable::p_hat] = c.p_hat;
  in[AeroVariable::q_hat] = c.q_hat;
  in[AeroVariable::r_hat] = c.r_hat;
  return in;
}

AeroParams load_f16() {
  const auto root = aw::YamlMap::load_file(f16_file);
  return read_aero_params(root.map("aerodynamics"), read_reference_geometry(root.map("reference")));
}

}  // namespace

TEST_CASE("F-16 coefficients equal the textbook's at breakpoints, between them and beyond") {
  const YAML::Node tables = YAML::LoadFile(reference_tables_path());
  const AeroParams f16 = load_f16();
  const std::vector<Case> cases{
      {10.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},         // every table at a breakpoint
      {15.0, 10.0, -12.0, 20.0, -30.0, 0.0, 0.0, 0.0},   // breakpoints of every axis
      {12.5, 0.0, -6.0, 0.0, 0.0, 0.0, 0.01, 0.0},       // mid-cell in alpha and elevator
      {7.3, 3.7, 4.1, -8.0, 11.0, 0.02, -0.005, 0.013},  // everything between breakpoints
      {-7.0, -13.0, 17.0, 5.0, -5.0, -0.01, 0.002, -0.02},
      {-12.0, 33.0, 25.0, 21.5, 30.0, 0.0, 0.0, 0.0},  // beyond the first/last breakpoints
      {47.0, -32.0, -25.0, -21.5, -30.0, 0.03, 0.01, 0.03},
  };
  for (const Case& c : cases) {
    CAPTURE(c.alpha_deg);
    CAPTURE(c.beta_deg);
    const auto expected = textbook_coefficients(tables, c);
    const AeroCoefficients got = evaluate_coefficients(f16, inputs_of(c));
    for (std::size_t k = 0; k < 6; ++k) {
      CAPTURE(k);
      CHECK(got.c[k] == doctest::Approx(expected[k]).epsilon(1e-9).scale(1.0));
    }
  }
}

TEST_CASE("a value computed by hand from the printed tables: CX and Cm at alpha 12.5, el -6") {
  // CX: rows alpha 10 and 15, columns el -12 and 0 of the cx table:
  //   alpha 10: (0.016 + 0.032)/2 = 0.024; alpha 15: (0.083 + 0.094)/2 = 0.0885; mean 0.05625
  // Cm: alpha 10: (0.110 - 0.006)/2 = 0.052; alpha 15: (0.141 + 0.010)/2 = 0.0755; 0.06375
  const AeroParams f16 = load_f16();
  const AeroCoefficients c = evaluate_coefficients(f16, inputs_of({12.5, 0, -6, 0, 0, 0, 0, 0}));
  CHECK(c.c[0] == doctest::Approx(0.05625));
  CHECK(c.c[4] == doctest::Approx(0.06375));
}

TEST_CASE("r x F transfer reproduces the textbook's CZ (xcgr - xcg) and CY (xcgr - xcg) c/b") {
  const AeroParams f16 = load_f16();
  const Case c{8.0, 6.0, -3.0, 4.0, 7.0, 0.01, 0.02, -0.01};
  const AeroCoefficients k = evaluate_coefficients(f16, inputs_of(c));
  const double qbar = 15000.0;
  const AeroWrench w =
      aero_wrench(f16, k, qbar, c.alpha_deg * aw::units::deg, c.beta_deg * aw::units::deg);
  const double cbar = f16.reference.chord_m;
  const double b = f16.reference.span_m;
  const double qs = qbar * f16.reference.wing_area_m2;
  const Eigen::Vector3d cg = f16.reference.aero_reference_m + Eigen::Vector3d(0.05 * cbar, 0, 0);
  // xcg = 0.30 c: the CG is 0.05 c ahead of the reference point (x forward).
  const Eigen::Vector3d m =
      moment_about_cg(w.moment_ref_b_nm, w.force_b_n, f16.reference.aero_reference_m, cg);
  CHECK(m.y() / (qs * cbar) == doctest::Approx(k.c[4] + k.c[2] * (0.35 - 0.30)));
  CHECK(m.z() / (qs * b) == doctest::Approx(k.c[5] - k.c[1] * (0.35 - 0.30) * cbar / b));
  CHECK(m.x() / (qs * b) == doctest::Approx(k.c[3]));
}

TEST_CASE("wind-axis drag opposes the air velocity and lift is perpendicular to it") {
  AeroParams p;
  p.reference.wing_area_m2 = 2.0;
  p.force_axes = ForceAxes::wind;
  AeroCoefficients c;
  c.c[0] = 0.1;  // CD
  c.c[2] = 0.8;  // CL
  const double alpha = 0.2, beta = -0.15, qbar = 1000.0;
  const Eigen::Vector3d v_dir(std::cos(alpha) * std::cos(beta), std::sin(beta),
                              std::sin(alpha) * std::cos(beta));
  const AeroWrench w = aero_wrench(p, c, qbar, alpha, beta);
  CHECK(w.force_b_n.dot(v_dir) == doctest::Approx(-0.1 * qbar * 2.0));
  CHECK(w.force_b_n.norm() == doctest::Approx(std::hypot(0.1, 0.8) * qbar * 2.0));
  // Lift lies in the plane of symmetry... of the wind axes: perpendicular to y_w.
  const Eigen::Vector3d yw(-std::cos(alpha) * std::sin(beta), std::cos(beta),
                           -std::sin(alpha) * std::sin(beta));
  CHECK(w.force_b_n.dot(yw) == doctest::Approx(0.0).scale(1.0));
  // At zero sideslip wind and stability axes coincide.
  AeroParams s = p;
  s.force_axes = ForceAxes::stability;
  const AeroWrench ws = aero_wrench(s, c, qbar, alpha, 0.0);
  const AeroWrench ww = aero_wrench(p, c, qbar, alpha, 0.0);
  CHECK((ws.force_b_n - ww.force_b_n).norm() == doctest::Approx(0.0).scale(1.0));
}

TEST_CASE("stability-axis moments rotate by alpha into body axes") {
  AeroParams p;
  p.moment_axes = MomentAxes::stability;
  AeroCoefficients c;
  c.c[3] = 1.0;  // pure stability-axis roll
  const double alpha = 0.3;
  const AeroWrench w = aero_wrench(p, c, 1.0, alpha, 0.0);
  CHECK(w.moment_ref_b_nm.x() == doctest::Approx(std::cos(alpha)));
  CHECK(w.moment_ref_b_nm.z() == doctest::Approx(std::sin(alpha)));
}

TEST_CASE("air angles from the body air velocity") {
  const AirAngles a = air_angles(Eigen::Vector3d(100.0, 10.0, 20.0));
  CHECK(a.alpha_rad == doctest::Approx(std::atan(0.2)));
  CHECK(a.beta_rad == doctest::Approx(std::asin(10.0 / a.speed_mps)));
  const AirAngles zero = air_angles(Eigen::Vector3d::Zero());
  CHECK(zero.alpha_rad == 0.0);
  CHECK(zero.beta_rad == 0.0);
}

TEST_CASE("bad aerodynamic data names file, line and key") {
  const aw::aircraft::ReferenceGeometry ref;
  auto load = [&](const std::string& text) {
    return read_aero_params(aw::YamlMap::load_string(text, "bad.yaml"), ref);
  };
  const std::string head = "force_axes: body\nmoment_axes: body\ncoefficients:\n  CX:\n";
  CHECK_THROWS_WITH_AS(load(head + "    - name: a\n      factors:\n        - {variable: alfa}\n"),
                       doctest::Contains("bad.yaml:7: coefficients.CX"), aw::YamlError);
  CHECK_THROWS_WITH_AS(load(head + "    - name: a\n      factors:\n        - {variable: alfa}\n"),
                       doctest::Contains("unknown variable 'alfa'"), aw::YamlError);
  CHECK_THROWS_WITH_AS(
      load(head + "    - name: a\n      factors:\n        - table:\n            axes:\n"
                  "              - {variable: alpha_rad, breakpoints: [0, 0.2, 0.1]}\n"
                  "            values: [1, 2, 3]\n"),
      doctest::Contains("bad.yaml:9:"), aw::YamlError);
  CHECK_THROWS_WITH_AS(
      load(head + "    - name: a\n      factors:\n        - table:\n            axes:\n"
                  "              - {variable: alpha_rad, breakpoints: [0, 0.1, 0.2]}\n"
                  "            values: [1, 2]\n"),
      doctest::Contains("wrong table shape"), aw::YamlError);
  CHECK_THROWS_WITH_AS(load(head + "    - name: a\n      factors:\n        - {constant: 1, "
                                   "variable: alpha_rad}\n"),
                       doctest::Contains("exactly one of"), aw::YamlError);
  CHECK_THROWS_WITH_AS(load("force_axes: body\nmoment_axes: body\ncoefficients:\n  CL: []\n"),
                       doctest::Contains("bad.yaml:4: coefficients.CL: unknown key"),
                       aw::YamlError);
  CHECK_THROWS_WITH_AS(load("force_axes: bodyish\nmoment_axes: body\ncoefficients: {}\n"),
                       doctest::Contains("bad.yaml:1: force_axes"), aw::YamlError);
}

TEST_CASE("C172P coefficients equal hand computations from JSBSim's c172p.xml tables") {
  const auto root =
      aw::YamlMap::load_file(std::string(AW_SOURCE_DIR) + "/data/aircraft/c172p.yaml");
  const AeroParams c172 =
      read_aero_params(root.map("aerodynamics"), read_reference_geometry(root.map("reference")));
  CHECK(c172.force_axes == ForceAxes::wind);
  AeroInputs in;
  in[AeroVariable::alpha_rad] = 0.15;
  in[AeroVariable::beta_rad] = 0.1;
  in[AeroVariable::flaps_deg] = 15.0;
  in[AeroVariable::elevator_rad] = 0.05;
  in[AeroVariable::aileron_rad] = 0.02;
  in[AeroVariable::rudder_rad] = -0.03;
  in[AeroVariable::p_hat] = 0.01;
  in[AeroVariable::q_hat] = 0.02;
  in[AeroVariable::r_hat] = -0.01;
  in[AeroVariable::height_agl_over_span] = 5.0;  // out of ground effect: k = 1
  const double tb = 0.1 / 0.349;                 // beta between 0 and 0.349 rad
  const double ta = (0.15 - 0.1396) / (0.1571 - 0.1396);
  // CD = CDo + CDDf(15) + CDwbh(0.15, 15) + 0.06 |de| + 0.17 |beta|
  const double cdwbh = (0.1232 + 0.1442) / 2 + ta * ((0.1353 + 0.1573) / 2 - (0.1232 + 0.1442) / 2);
  const double cd = 0.027 + (0.007 + 0.012) / 2 + cdwbh + 0.06 * 0.05 + 0.17 * 0.1;
  // CY = CYb(beta, 15) + 0.187 dr + p_hat CYp(alpha clamped at 0.094, 15) + r_hat CYr(...)
  const double cy = tb * (-0.137 - 0.106) / 2 + 0.187 * -0.03 + 0.01 * (-0.145 - 0.231) / 2 +
                    -0.01 * (0.267 + 0.215) / 2;
  // CL = CLwbh(0.15) + CLDf(15) + 0.43 de + 3.9 q_hat
  const double cl = (1.02 + 1.08) / 2 + (0.2 + 0.3) / 2 + 0.43 * 0.05 + 3.9 * 0.02;
  // Cl = Clb(beta) - 0.484 p_hat + r_hat Clr(0.094, 15) - 0.229 da + 0.0147 dr
  const double roll =
      tb * -0.0322 - 0.484 * 0.01 + -0.01 * (0.1869 + 0.2317) / 2 - 0.229 * 0.02 + 0.0147 * -0.03;
  // Cm = 0.1 - 1.8 alpha - 12.4 q_hat - 1.122 de + Cmdf(15)
  const double pitch = 0.1 - 1.8 * 0.15 - 12.4 * 0.02 - 1.122 * 0.05 + (-0.0654 - 0.0981) / 2;
  // Cn = Cnb(beta) - 0.0278 p_hat - 0.0937 r_hat + 0.0053 da - 0.043 dr
  const double yaw = tb * 0.0205 - 0.0278 * 0.01 - 0.0937 * -0.01 + 0.0053 * 0.02 - 0.043 * -0.03;
  const AeroCoefficients c = evaluate_coefficients(c172, in);
  CHECK(c.c[0] == doctest::Approx(cd).epsilon(1e-9));
  CHECK(c.c[1] == doctest::Approx(cy).epsilon(1e-9));
  CHECK(c.c[2] == doctest::Approx(cl).epsilon(1e-9));
  CHECK(c.c[3] == doctest::Approx(roll).epsilon(1e-9));
  CHECK(c.c[4] == doctest::Approx(pitch).epsilon(1e-9));
  CHECK(c.c[5] == doctest::Approx(yaw).epsilon(1e-9));

  // In ground effect at h/b = 0.15: kCLge = 1.09 scales CLwbh and CLDf, kCDge = 0.629
  // scales CDwbh and CDDf.
  in[AeroVariable::height_agl_over_span] = 0.15;
  const AeroCoefficients g = evaluate_coefficients(c172, in);
  CHECK(g.c[2] - c.c[2] == doctest::Approx(0.09 * ((1.02 + 1.08) / 2 + 0.25)).epsilon(1e-9));
  CHECK(g.c[0] - c.c[0] == doctest::Approx(-0.371 * (cdwbh + 0.0095)).epsilon(1e-9));
}
