// The assembled force model against published results: the F-16 at the textbook's
// level-flight trims (Stevens & Lewis Table 3.6-2) balances its weight and pitching
// moment; bad files never yield a model.
#include "aircraft/airframe.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "common/units.hpp"

using namespace aw::aircraft;
namespace units = aw::units;

namespace {

const std::string f16_file = std::string(AW_SOURCE_DIR) + "/data/aircraft/f16.yaml";

Eigen::Vector3d cg_of(const aw::YamlMap& root) {
  const auto cg = root.map("mass").array<3>("cg_m");
  return {cg[0], cg[1], cg[2]};
}

// Stevens & Lewis air data at sea level: rho = 2.377e-3 slug/ft^3, T = 519 R.
AirState textbook_sea_level() {
  AirState a;
  a.density_kgpm3 = 2.377e-3 * units::slug / (units::ft * units::ft * units::ft);
  a.temperature_k = 519.0 * 5.0 / 9.0;
  a.speed_of_sound_mps = std::sqrt(1.4 * 1716.3 * 519.0) * units::ft;
  return a;
}

struct Trim {
  double vt_fps, throttle, alpha_deg, elevator_deg;
};

}  // namespace

TEST_CASE("the F-16 at the textbook's level-flight trims balances weight and pitching moment") {
  const auto root = aw::YamlMap::load_file(f16_file);
  const Airframe f16(read_airframe_params(root, cg_of(root)));
  const double weight_n = 20490.45 * units::lbf;
  const double qsc_unit = 300.0 * units::ft * units::ft * 11.32 * units::ft;
  // Table 3.6-2 (xcg = 0.35 c, sea level), printed to three significant figures.
  const std::vector<Trim> trims{
      {130, 0.816, 45.6, 20.1},    {140, 0.736, 40.3, -1.36},   {150, 0.619, 34.6, 0.173},
      {170, 0.464, 27.2, 0.621},   {200, 0.287, 19.7, 0.723},   {260, 0.148, 11.6, -0.090},
      {300, 0.122, 8.49, -0.591},  {350, 0.107, 5.87, -0.539},  {400, 0.108, 4.16, -0.591},
      {440, 0.113, 3.19, -0.671},  {500, 0.137, 2.14, -0.756},  {540, 0.160, 1.63, -0.798},
      {600, 0.200, 1.04, -0.846},  {640, 0.230, 0.742, -0.871}, {700, 0.282, 0.382, -0.900},
      {800, 0.378, -0.045, -0.943}};
  for (const Trim& t : trims) {
    CAPTURE(t.vt_fps);
    const double alpha = t.alpha_deg * units::deg;
    const double v = t.vt_fps * units::ft;
    FlightCondition fc;
    fc.air = textbook_sea_level();
    fc.v_air_b_mps = v * Eigen::Vector3d(std::cos(alpha), 0.0, std::sin(alpha));
    ControlInputs u;
    u.throttle = t.throttle;
    u.elevator = t.elevator_deg / 25.0;
    std::vector<double> x(f16.state_size()), xdot(f16.state_size());
    f16.initial_state_at(fc, u, x);
    const Wrench w = f16.evaluate(fc, u, x, xdot);
    // Level flight, theta = alpha: body-axis weight (-W sin(theta), 0, W cos(theta)).
    const Eigen::Vector3d residual =
        w.force_b_n + weight_n * Eigen::Vector3d(-std::sin(alpha), 0.0, std::cos(alpha));
    CHECK(std::abs(residual.x()) < 3e-3 * weight_n);
    CHECK(std::abs(residual.z()) < 3e-3 * weight_n);
    const double qbar = 0.5 * fc.air.density_kgpm3 * v * v;
    CHECK(std::abs(w.moment_b_nm.y() / (qbar * qsc_unit)) < 3e-4);  // Cm
    CHECK(w.force_b_n.y() == doctest::Approx(0.0).scale(1.0));
    CHECK(xdot[f16.jet_state(0)] == doctest::Approx(0.0).scale(1.0));  // engine settled
  }
}

TEST_CASE("the F-16 carries the textbook's engine angular momentum") {
  const auto root = aw::YamlMap::load_file(f16_file);
  const Airframe f16(read_airframe_params(root, cg_of(root)));
  FlightCondition fc;
  std::vector<double> x(f16.state_size()), xdot(f16.state_size());
  const Wrench w = f16.evaluate(fc, ControlInputs{}, x, xdot);
  CHECK(w.rotor_momentum_b_kgm2ps.x() ==
        doctest::Approx(160.0 * units::slug * units::ft * units::ft));
}

TEST_CASE("a file that fails validation yields no force model") {
  const auto root = aw::YamlMap::load_file(f16_file);
  std::string text;
  {
    std::ifstream in(f16_file);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Break the last table of the file (a thrust row) by removing one number.
  const std::size_t at = text.rfind("[2500, 2600, 2835, 3215, 3950, 5057]");
  REQUIRE(at != std::string::npos);
  text.replace(at, 36, "[2500, 2600, 2835, 3215, 3950]");
  const auto broken = aw::YamlMap::load_string(text, "f16-broken.yaml");
  std::unique_ptr<ForceModel> model;
  CHECK_THROWS_WITH_AS(model = read_force_model(broken, cg_of(root)),
                       doctest::Contains("f16-broken.yaml:"), aw::YamlError);
  CHECK_THROWS_WITH_AS(read_force_model(broken, cg_of(root)),
                       doctest::Contains("propulsion.engines[0].thrust.max.thrust_lbf[5]"),
                       aw::YamlError);
  CHECK(model == nullptr);
}

TEST_CASE("every aircraft data file builds a force model") {
  for (const char* name : {"f16", "c172p", "sportstar"}) {
    CAPTURE(name);
    const auto root =
        aw::YamlMap::load_file(std::string(AW_SOURCE_DIR) + "/data/aircraft/" + name + ".yaml");
    std::unique_ptr<ForceModel> model;
    CHECK_NOTHROW(model = read_force_model(root, cg_of(root)));
    REQUIRE(model != nullptr);
    // At rest in still air, high above the ground, nothing but thrust acts.
    FlightCondition fc;
    fc.altitude_m = fc.height_agl_m = 1000.0;
    std::vector<double> x(model->state_size()), xdot(model->state_size());
    model->initial_state_at(fc, ControlInputs{}, x);
    const Wrench w = model->evaluate(fc, ControlInputs{}, x, xdot);
    CHECK(w.force_b_n.allFinite());
    CHECK(w.force_b_n.y() == doctest::Approx(0.0).scale(1.0));
  }
}

TEST_CASE("the SportStar estimate: its polar is CD0 + k CL^2 and it is statically stable") {
  const auto root =
      aw::YamlMap::load_file(std::string(AW_SOURCE_DIR) + "/data/aircraft/sportstar.yaml");
  const Airframe s(read_airframe_params(root, cg_of(root)));
  // The lift table (stated in the file) between its breakpoints, flaps up, out of ground
  // effect; the file's derivation: CD0 = 0.028, k = 0.054, so (L/D)max = 1/(2 sqrt(k CD0)).
  const std::vector<double> alpha_deg{-10, -5, 0, 5, 10, 13};
  const std::vector<double> cl_table{-0.600, -0.171, 0.257, 0.686, 1.114, 1.372};
  auto coefficients_at = [&](double a_deg) {
    FlightCondition fc;
    fc.altitude_m = fc.height_agl_m = 1000.0;
    const double a = a_deg * units::deg;
    fc.v_air_b_mps = 50.0 * Eigen::Vector3d(std::cos(a), 0.0, std::sin(a));
    std::vector<double> x(s.state_size()), xdot(s.state_size());
    s.initial_state_at(fc, ControlInputs{}, x);
    return s.outputs(fc, ControlInputs{}, x, xdot);
  };
  double best = 0.0;
  for (double a = -4.0; a <= 12.0; a += 0.25) {
    const auto out = coefficients_at(a);
    std::size_t i = 0;
    while (alpha_deg[i + 1] < a) ++i;
    const double cl = cl_table[i] + (cl_table[i + 1] - cl_table[i]) * (a - alpha_deg[i]) /
                                        (alpha_deg[i + 1] - alpha_deg[i]);
    CHECK(out.coefficients.c[2] == doctest::Approx(cl));
    CHECK(out.coefficients.c[0] == doctest::Approx(0.028 + 0.054 * cl * cl));
    best = std::max(best, out.coefficients.c[2] / out.coefficients.c[0]);
  }
  CHECK(best == doctest::Approx(1.0 / (2.0 * std::sqrt(0.054 * 0.028))).epsilon(2e-3));
  // Static stability about the CG: dCm/dCL < 0 (a neutral point behind the CG).
  const auto lo = coefficients_at(2.0);
  const auto hi = coefficients_at(6.0);
  const double qsc = lo.qbar_pa * 10.578 * 1.23;
  const double dcm = (hi.total.moment_b_nm.y() - lo.total.moment_b_nm.y()) / qsc;
  const double dcl = hi.coefficients.c[2] - lo.coefficients.c[2];
  CHECK(dcm / dcl < -0.05);
  CHECK(dcm / dcl > -0.25);
}

TEST_CASE("the SportStar's alpha-dot filter tracks alpha in flight and freezes at a walking pace") {
  const auto root =
      aw::YamlMap::load_file(std::string(AW_SOURCE_DIR) + "/data/aircraft/sportstar.yaml");
  const Airframe s(read_airframe_params(root, cg_of(root)));
  const double tau = root.map("aerodynamics").get<double>("alpha_dot_time_constant_s");
  auto condition = [](double speed_mps, double alpha_deg) {
    FlightCondition fc;
    fc.altitude_m = fc.height_agl_m = 1000.0;
    const double a = alpha_deg * units::deg;
    fc.v_air_b_mps = speed_mps * Eigen::Vector3d(std::cos(a), 0.0, std::sin(a));
    return fc;
  };
  std::vector<double> x(s.state_size()), xdot(s.state_size());
  s.initial_state_at(condition(50.0, 5.0), ControlInputs{}, x);
  // The filter is the state that a change of alpha alone moves: x' = (alpha - x) / tau.
  s.outputs(condition(50.0, 6.0), ControlInputs{}, x, xdot);
  std::size_t filter = x.size();
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::abs(xdot[i] - 1.0 * units::deg / tau) < 1e-9) filter = i;
  }
  REQUIRE(filter < x.size());
  CHECK(x[filter] == doctest::Approx(5.0 * units::deg));
  // Rolling backwards at 0.3 m/s, alpha = 180 deg: the filter holds still instead of
  // chasing an angle that flips by 360 deg whenever the aircraft rocks.
  s.outputs(condition(0.3, 180.0), ControlInputs{}, x, xdot);
  CHECK(xdot[filter] == 0.0);
  // At 0.75 m/s, half way up the blend, it moves at half the rate.
  s.outputs(condition(0.75, 6.0), ControlInputs{}, x, xdot);
  CHECK(xdot[filter] == doctest::Approx(0.5 * 1.0 * units::deg / tau));
  // Across the 180 deg seam (a tailwind on the ground at 20 m/s) it takes the short way:
  // from -179 deg to alpha = 179 deg is -2 deg, not +358 deg.
  x[filter] = -179.0 * units::deg;
  s.outputs(condition(20.0, 179.0), ControlInputs{}, x, xdot);
  CHECK(xdot[filter] == doctest::Approx(-2.0 * units::deg / tau));
}

TEST_CASE("the SportStar's loaded contacts: wheels pressed in, not a tyre springing back") {
  // Level, its nose and main wheels 2 cm into the runway (the tail skid and the wing tips
  // clear): each carries k d + c v_down, worked by hand from the file's springs and
  // dampers. Rising at 0.1 m/s all three still push (nose 380 - 135 N, mains 980 - 352
  // N); at 1 m/s their dampers pull the force to zero (380 - 1350, 980 - 3520 N) while
  // they are still pressed in: their roots below zero, but no load and no stiffness.
  const auto root =
      aw::YamlMap::load_file(std::string(AW_SOURCE_DIR) + "/data/aircraft/sportstar.yaml");
  const Airframe s(read_airframe_params(root, cg_of(root)));
  const GearParams& gear = *s.params().gear;
  REQUIRE(gear.points.size() == 6);
  const Eigen::Vector3d cg = s.params().cg_m;
  const double touch = (gear.points[1].position_m - cg).z();  // CG height at the mains' touch
  std::vector<double> x(s.state_size());
  s.initial_state(ControlInputs{}, x);
  const auto at = [&](double h, double v_down) {
    FlightCondition fc;
    fc.altitude_m = fc.height_agl_m = h;
    fc.v_ned_mps = Eigen::Vector3d(0.0, 0.0, v_down);
    return fc;
  };
  std::vector<double> g(s.root_count());
  // Rising at 0.28 m/s the nose still pushes (380 - 378 N), the mains no longer (980 -
  // 985.6 N): a set of one.
  for (const double v_down : {0.0, -0.1, -0.28, -1.0}) {
    CAPTURE(v_down);
    const FlightCondition fc = at(touch - 0.02, v_down);
    s.roots(fc, x, g);
    CHECK(g[0] < 0.0);  // nose, left and right main pressed in
    CHECK(g[1] < 0.0);
    CHECK(g[2] < 0.0);
    for (std::size_t i = 3; i < 6; ++i) CHECK(g[i] > 0.0);
    const std::uint64_t loaded = v_down > -0.2 ? 0b111 : v_down > -0.5 ? 0b001 : 0;
    CHECK(s.loaded_contacts(fc, x) == std::optional<std::uint64_t>(loaded));
  }
  CHECK(s.loaded_contacts(at(touch + 0.5, 0.0), x) == std::optional<std::uint64_t>(0));
}
