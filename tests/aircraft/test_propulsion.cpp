// Engines against their defining laws: the Stevens & Lewis power lag (its rules and the
// exponential it gives above 50 %), the F-16 thrust tables as printed, the propeller
// relations T = C_T rho n^2 D^4, Q = C_P rho n^2 D^5 / 2 pi with torque balance, the
// IO-320 against JSBSim's FGPiston equations worked by hand, and the constant-torque engine.
#include "aircraft/propulsion.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "aircraft/airframe.hpp"
#include "common/units.hpp"

using namespace aw::aircraft;
namespace units = aw::units;

namespace {

const std::string f16_file = std::string(AW_SOURCE_DIR) + "/data/aircraft/f16.yaml";

JetEngineParams f16_engine() {
  const auto root = aw::YamlMap::load_file(f16_file);
  return read_propulsion_params(root.map("propulsion")).jets.at(0);
}

}  // namespace

TEST_CASE("the textbook power lag: its four regimes, computed by hand") {
  // Pc >= 50, P >= 50: k = 5 toward Pc.
  CHECK(stevens_lewis_power_rate(60.0, 90.0) == doctest::Approx(150.0));
  // Pc >= 50, P < 50: toward 60 with 1/tau = rtau(60 - P) = 1.9 - 0.036 * 30 = 0.82.
  CHECK(stevens_lewis_power_rate(30.0, 80.0) == doctest::Approx(0.82 * 30.0));
  // Pc < 50, P >= 50: k = 5 toward 40.
  CHECK(stevens_lewis_power_rate(70.0, 20.0) == doctest::Approx(-150.0));
  // Pc < 50, P < 50: toward Pc, rtau(20) = 1; rtau(-40) = 1 too (dp <= 25).
  CHECK(stevens_lewis_power_rate(20.0, 40.0) == doctest::Approx(20.0));
  CHECK(stevens_lewis_power_rate(45.0, 5.0) == doctest::Approx(-40.0));
  CHECK(stevens_lewis_rtau(60.0) == doctest::Approx(0.1));
}

TEST_CASE("the throttle gearing is the textbook's two lines") {
  const JetEngineParams e = f16_engine();
  for (double t : {0.0, 0.3, 0.77, 0.8, 0.9, 1.0}) {
    CAPTURE(t);
    const double textbook = t <= 0.77 ? 64.94 * t : 217.38 * t - 117.38;
    CHECK(jet_commanded_power_percent(e, t) == doctest::Approx(textbook).epsilon(2e-4));
  }
  CHECK(jet_commanded_power_percent(e, 2.0) == doctest::Approx(100.0));
  CHECK(jet_commanded_power_percent(e, std::nan("")) == doctest::Approx(0.0));
}

TEST_CASE("F-16 thrust at table points and between them, computed from the printed tables") {
  const JetEngineParams e = f16_engine();
  const double kft = 1000.0 * units::ft;
  // Breakpoints: 10,000 ft, Mach 0.4: idle 25, mil 9312, max 16860 lbf.
  CHECK(jet_thrust_n(e, 0.0, 10 * kft, 0.4) == doctest::Approx(25.0 * units::lbf));
  CHECK(jet_thrust_n(e, 50.0, 10 * kft, 0.4) == doctest::Approx(9312.0 * units::lbf));
  CHECK(jet_thrust_n(e, 100.0, 10 * kft, 0.4) == doctest::Approx(16860.0 * units::lbf));
  // Cell centre (5,000 ft, Mach 0.3) at 25 %: idle = (635 + 60 + 425 + 25)/4 = 286.25,
  // mil = (12680 + 12610 + 9150 + 9312)/4 = 10938; T = 286.25 + (10938 - 286.25)/2.
  CHECK(jet_thrust_n(e, 25.0, 5 * kft, 0.3) == doctest::Approx(5612.125 * units::lbf));
  // (25,000 ft, Mach 0.7) at 75 %: mil = (7090 + 7750 + 4660 + 5320)/4 = 6205,
  // max = (13760 + 15975 + 9285 + 11115)/4 = 12533.75; T = 6205 + (12533.75 - 6205)/2.
  CHECK(jet_thrust_n(e, 75.0, 25 * kft, 0.7) == doctest::Approx(9369.375 * units::lbf));
}

TEST_CASE("above 50 % the power follows 100 - 40 exp(-5 t) after a throttle step") {
  const auto root = aw::YamlMap::load_file(f16_file);
  const auto cg = root.map("mass").array<3>("cg_m");
  const Airframe f16(read_airframe_params(root, {cg[0], cg[1], cg[2]}));
  std::vector<double> x(f16.state_size(), 0.0), k1(x.size()), k2(x.size()), k3(x.size()),
      k4(x.size()), tmp(x.size());
  const std::size_t s = f16.jet_state(0);
  x[s] = 60.0;
  FlightCondition fc;
  ControlInputs u;
  u.throttle = 1.0;
  const double dt = 1e-3;
  auto f = [&](const std::vector<double>& y, std::vector<double>& dy) {
    f16.evaluate(fc, u, y, dy);
  };
  for (int i = 0; i < 500; ++i) {  // classical RK4 to t = 0.5 s
    f(x, k1);
    for (std::size_t j = 0; j < x.size(); ++j) tmp[j] = x[j] + 0.5 * dt * k1[j];
    f(tmp, k2);
    for (std::size_t j = 0; j < x.size(); ++j) tmp[j] = x[j] + 0.5 * dt * k2[j];
    f(tmp, k3);
    for (std::size_t j = 0; j < x.size(); ++j) tmp[j] = x[j] + dt * k3[j];
    f(tmp, k4);
    for (std::size_t j = 0; j < x.size(); ++j) {
      x[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
    }
  }
  CHECK(x[s] == doctest::Approx(100.0 - 40.0 * std::exp(-2.5)).epsilon(1e-9));
}

TEST_CASE("bad engine data names file, line and key") {
  const auto bad =
      aw::YamlMap::load_string("engines:\n  - name: x\n    type: turbofan\n", "engine.yaml");
  CHECK_THROWS_WITH_AS(
      read_propulsion_params(bad),
      doctest::Contains("engine.yaml:3: engines[0].type: must be 'jet' or 'piston'"),
      aw::YamlError);
}

namespace {

const std::string c172_file = std::string(AW_SOURCE_DIR) + "/data/aircraft/c172p.yaml";
const std::string sportstar_file = std::string(AW_SOURCE_DIR) + "/data/aircraft/sportstar.yaml";

PistonEngineParams piston_of(const std::string& file) {
  const auto root = aw::YamlMap::load_file(file);
  return read_propulsion_params(root.map("propulsion")).pistons.at(0);
}

// The whole force model of a data file, about its CG.
Airframe airframe_of(const std::string& file) {
  const auto root = aw::YamlMap::load_file(file);
  const auto cg = root.map("mass").array<3>("cg_m");
  return Airframe(read_airframe_params(root, {cg[0], cg[1], cg[2]}));
}

PistonEngineParams c172_engine() {
  return piston_of(c172_file);
}

constexpr double inhg = 3386.389;  // Pa
constexpr double hp = 745.69987;   // W

double rpm(double omega) {
  return omega * 60.0 / (2.0 * std::numbers::pi);
}
double radps(double revs_per_min) {
  return revs_per_min * 2.0 * std::numbers::pi / 60.0;
}

AirState sea_level() {
  return AirState{};
}  // ISA: 1.225 kg/m^3, 101325 Pa, 288.15 K

}  // namespace

TEST_CASE("the IO-320's intake meets JSBSim's two calibration points exactly") {
  // FGPiston sizes the airbox so that full throttle at the rated 2700 rpm and the
  // reference pressure 101320.73 Pa gives maxmp (28.5 inHg), and the throttle so that a
  // closed throttle at the idle 550 rpm gives minmp (10 inHg); MAP scales with p_ram.
  const PistonEngineParams e = c172_engine();
  REQUIRE(e.manifold);
  const ManifoldPressureEngineParams& m = *e.manifold;
  AirState reference = sea_level();
  reference.pressure_pa = manifold_reference_pressure_pa;
  CHECK(manifold_pressure_pa(m, 1.0, reference, 0.0, radps(2700.0)) ==
        doctest::Approx(28.5 * inhg).epsilon(1e-12));
  CHECK(manifold_pressure_pa(m, 0.0, reference, 0.0, radps(550.0)) ==
        doctest::Approx(10.0 * inhg).epsilon(1e-12));
  // Twice the ambient pressure, twice the manifold pressure.
  AirState dense = reference;
  dense.pressure_pa *= 2.0;
  CHECK(manifold_pressure_pa(m, 0.3, dense, 0.0, radps(1800.0)) ==
        doctest::Approx(2.0 * manifold_pressure_pa(m, 0.3, reference, 0.0, radps(1800.0))));
  // Ram pressure adds to the ambient pressure at the intake.
  CHECK(manifold_pressure_pa(m, 1.0, reference, 500.0, radps(2700.0)) ==
        doctest::Approx(28.5 * inhg * (manifold_reference_pressure_pa + 500.0) /
                        manifold_reference_pressure_pa));
}

TEST_CASE("the IO-320 at full throttle, sea level: JSBSim's FGPiston power, computed by hand") {
  // FGPiston's chain for eng_io320.xml (bsfc 0.32 lb/hp/h, 320 in^3) and its defaults,
  // evaluated by hand at 101325 Pa, 288.15 K, mixture 1 (phi = 1.3, fuel/air 0.08844,
  // mixture efficiency 1), no ram:
  //   2700 rpm: MAP 28.501 inHg, indicated 253.64 hp, pumping + friction -37.12 hp -> 216.52 hp
  //   2300 rpm: MAP 28.703 inHg, indicated 217.55 hp, pumping + friction -27.87 hp -> 189.68 hp
  // (JSBSim's R_air = 287.3 J/kg/K against ISA's 287.05 makes its air 0.09 % thinner; the
  // tolerance covers that.) The rated 160 hp is not what this model gives: FGPiston uses
  // maxhp only to derive a bsfc when the file gives none, and eng_io320.xml gives 0.32.
  const PistonEngineParams e = c172_engine();
  const AirState air = sea_level();
  CHECK(piston_shaft_power_w(e, 1.0, air, 0.0, radps(2700.0)) ==
        doctest::Approx(216.52 * hp).epsilon(2e-3));
  CHECK(piston_shaft_power_w(e, 1.0, air, 0.0, radps(2300.0)) ==
        doctest::Approx(189.68 * hp).epsilon(2e-3));
  CHECK(piston_shaft_power_w(e, 1.0, air, 0.0, radps(2700.0)) > 160.0 * hp);
  // Closed throttle at 550 rpm: MAP 10.0 inHg, 13.08 hp indicated, -4.56 hp -> 8.53 hp.
  CHECK(piston_shaft_power_w(e, 0.0, air, 0.0, radps(550.0)) ==
        doctest::Approx(8.53 * hp).epsilon(5e-3));
}

TEST_CASE("static propeller: the torque balance speed, and T = C_T(0) rho n^2 D^4 there") {
  // At V = 0 the advance ratio is 0: C_T = 0.073 and C_P = 0.066 (prop_75in2f.xml, J = 0).
  const PistonEngineParams e = c172_engine();
  const double rho = 1.225;
  const double d = 75.0 * units::inch;
  const Airframe c172 = airframe_of(c172_file);
  std::vector<double> x(c172.state_size());
  ControlInputs u;
  u.throttle = 1.0;
  c172.initial_state_at(FlightCondition{}, u, x);
  const double omega = x[c172.propeller_state(0)];
  const double n = omega / (2.0 * std::numbers::pi);
  // Power absorbed by the propeller equals the engine's shaft power ...
  CHECK(0.066 * rho * n * n * n * std::pow(d, 5) ==
        doctest::Approx(piston_shaft_power_w(e, 1.0, sea_level(), 0.0, omega)).epsilon(1e-9));
  // ... and the thrust is C_T(0) rho n^2 D^4.
  const PropellerOutput at = piston_propeller(e, 1.0, rho, 0.0, omega);
  CHECK(at.thrust_n == doctest::Approx(0.073 * rho * n * n * std::pow(d, 4)));
  // The same balance solved by hand from the power chain above: 2538 rpm, 2107 N (a C172P
  // makes 2280-2400 rpm static; JSBSim's model, with its 216 hp, turns faster).
  CHECK(rpm(omega) == doctest::Approx(2538.0).epsilon(2e-3));
  CHECK(at.thrust_n == doctest::Approx(2107.0).epsilon(4e-3));
}

TEST_CASE("at 28 m/s the balance holds with C_T and C_P interpolated by hand at J") {
  // The take-off's end: 28 m/s along the shaft. J falls between the 0.3 and 0.4 rows of
  // prop_75in2f.xml: C_T 0.071 -> 0.069, C_P 0.066 -> 0.060.
  const PistonEngineParams e = c172_engine();
  const double rho = 1.225;
  const double d = 75.0 * units::inch;
  const double v = 28.0;
  const Airframe c172 = airframe_of(c172_file);
  std::vector<double> x(c172.state_size());
  ControlInputs u;
  u.throttle = 1.0;
  FlightCondition fc;
  fc.v_air_b_mps = Eigen::Vector3d(v, 0.0, 0.0);
  c172.initial_state_at(fc, u, x);
  const double omega = x[c172.propeller_state(0)];
  const double n = omega / (2.0 * std::numbers::pi);
  const double j = v / (n * d);
  REQUIRE(j > 0.3);
  REQUIRE(j < 0.4);
  const double ct = 0.071 + (j - 0.3) / 0.1 * (0.069 - 0.071);
  const double cp = 0.066 + (j - 0.3) / 0.1 * (0.060 - 0.066);
  CHECK(cp * rho * n * n * n * std::pow(d, 5) ==
        doctest::Approx(piston_shaft_power_w(e, 1.0, sea_level(), v, omega)).epsilon(1e-9));
  const PropellerOutput at = piston_propeller(e, 1.0, rho, v, omega);
  CHECK(at.thrust_n == doctest::Approx(ct * rho * n * n * std::pow(d, 4)));
  CHECK(at.advance_ratio == doctest::Approx(j));
  // Faster than static (C_P falls with J), and the thrust stays near its static value.
  CHECK(rpm(omega) > 2538.0);
  CHECK(at.thrust_n == doctest::Approx(2107.0).epsilon(0.03));
}

TEST_CASE("the IO-320's power rises with throttle and speed, falls with altitude") {
  const PistonEngineParams e = c172_engine();
  const AirState sl = sea_level();
  double previous = -1e9;
  for (double t = 0.0; t <= 1.0; t += 0.125) {
    const double p = piston_shaft_power_w(e, t, sl, 0.0, radps(2400.0));
    CHECK(p > previous);
    previous = p;
  }
  CHECK(piston_shaft_power_w(e, 1.0, sl, 0.0, radps(2000.0)) <
        piston_shaft_power_w(e, 1.0, sl, 0.0, radps(2600.0)));
  // 8000 ft ISA, mixture left at its sea-level setting: less power.
  const AirState high = isa_air_of_density(0.96287);
  CHECK(piston_shaft_power_w(e, 1.0, high, 0.0, radps(2400.0)) <
        0.85 * piston_shaft_power_w(e, 1.0, sl, 0.0, radps(2400.0)));
  // A NaN throttle is a closed throttle; the torque is finite at standstill.
  CHECK(piston_shaft_power_w(e, std::nan(""), sl, 0.0, radps(1000.0)) ==
        doctest::Approx(piston_shaft_power_w(e, 0.0, sl, 0.0, radps(1000.0))));
  const PropellerOutput rest = piston_propeller(e, 1.0, sl, 0.0, 0.0);
  CHECK(std::isfinite(rest.engine_torque_nm));
  CHECK(rest.engine_torque_nm ==
        doctest::Approx(piston_shaft_power_w(e, 1.0, sl, 0.0, radps(550.0)) / radps(550.0)));
  CHECK(rest.speed_rate_radps2 > 0.0);
}

TEST_CASE("air of a given density: the ISA troposphere's pressure and temperature") {
  // U.S. Standard Atmosphere 1976 at 3000 m geopotential: 70121 Pa, 268.65 K, 0.90925 kg/m^3.
  const AirState a = isa_air_of_density(0.909254);
  CHECK(a.pressure_pa == doctest::Approx(70121.1).epsilon(1e-4));
  CHECK(a.temperature_k == doctest::Approx(268.65).epsilon(1e-4));
  const AirState sl = isa_air_of_density(1.225);
  CHECK(sl.pressure_pa == doctest::Approx(101325.0).epsilon(1e-6));
}

TEST_CASE("a bad manifold-pressure engine is rejected with file, line and key") {
  const std::string good = R"(engines:
  - name: x
    type: piston
    rated_rpm: 2700
    thrust_line: {position_m: [0, 0, 0], pitch_angle_deg: 0, yaw_angle_deg: 0}
    manifold_pressure_engine:
      displacement_in3: 320.0
      stroke_in: 4.375
      compression_ratio: 8.5
      volumetric_efficiency: 0.85
      bsfc_lb_per_hp_h: 0.32
      max_manifold_pressure_inhg: 28.5
      min_manifold_pressure_inhg: MINMP
      idle_rpm: 550
      peak_mean_piston_speed_fps: 100.0
      static_fmep_pa: 46500.0
      dynamic_fmep_pa_per_mps: 18400.0
      static_friction_hp: 1.5
      ram_air_factor: 1.0
      mixture: 1.0
      mixture_efficiency: {fuel_air_ratio: [0.05, 0.125], efficiency: [1, 1]}
    propeller:
      diameter_m: 1.9
      inertia_kgm2: 2.0
      sense: 1
      advance_ratio: [0, 1]
      thrust_coefficient: [0.07, 0.0]
      power_coefficient: [0.06, 0.02]
)";
  auto with = [&](const std::string& minmp) {
    std::string text = good;
    text.replace(text.find("MINMP"), 5, minmp);
    return aw::YamlMap::load_string(text, "engine.yaml");
  };
  CHECK(read_propulsion_params(with("10.0")).pistons.at(0).manifold.has_value());
  CHECK_THROWS_WITH_AS(read_propulsion_params(with("30.0")), doctest::Contains("engine.yaml:13: "),
                       aw::YamlError);
  CHECK_THROWS_WITH_AS(
      read_propulsion_params(with("28.5")),
      doctest::Contains("min_manifold_pressure_inhg: must be below max_manifold_pressure_inhg"),
      aw::YamlError);
  CHECK_THROWS_WITH_AS(read_propulsion_params(with("10.0\n      carburettor_heat: 1")),
                       doctest::Contains("carburettor_heat"), aw::YamlError);
}

TEST_CASE("propeller spin-up from rest follows omega_inf tanh(t sqrt(Q k) / I)") {
  // The SportStar's constant-torque engine. At V = 0, I dw/dt = Q - k w^2 with
  // k = C_P(0) rho D^5 / (8 pi^3): a Riccati equation.
  const PistonEngineParams e = piston_of(sportstar_file);
  REQUIRE(!e.manifold);
  const double rho = 1.225;
  const double d = e.propeller.diameter_m;
  const double q = piston_propeller(e, 1.0, rho, 0.0, 0.0).engine_torque_nm;
  const double k = e.propeller.power_coefficient(0.0) * rho * std::pow(d, 5) /
                   (8.0 * std::pow(std::numbers::pi, 3));
  const double inertia = e.propeller.inertia_kgm2;
  double w = 0.0;
  const double dt = 1e-4;
  auto f = [&](double y) { return piston_propeller(e, 1.0, rho, 0.0, y).speed_rate_radps2; };
  for (int i = 0; i < 5000; ++i) {  // RK4 to 0.5 s
    const double k1 = f(w), k2 = f(w + 0.5 * dt * k1), k3 = f(w + 0.5 * dt * k2),
                 k4 = f(w + dt * k3);
    w += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  const double w_inf = std::sqrt(q / k);
  CHECK(w == doctest::Approx(w_inf * std::tanh(0.5 * std::sqrt(q * k) / inertia)).epsilon(1e-6));
}

TEST_CASE("constant-torque engine: power falls with density by the Gagg-Ferrar law") {
  const PistonEngineParams e = piston_of(sportstar_file);
  const double rated = e.rated_speed_radps;
  const double full = piston_shaft_power_w(e, 1.0, 1.225, rated);
  CHECK(full == doctest::Approx(73500.0));  // the Rotax 912's 100 hp in the file
  CHECK(piston_shaft_power_w(e, 1.0, 0.6125, rated) / full == doctest::Approx(0.5 - 0.5 / 7.55));
  CHECK(piston_shaft_power_w(e, 0.0, 1.225, rated) / full == doctest::Approx(e.min_throttle));
  CHECK(piston_shaft_power_w(e, std::nan(""), 1.225, rated) / full ==
        doctest::Approx(e.min_throttle));
}

TEST_CASE("a clockwise propeller rolls the airframe left and carries I omega along the shaft") {
  const auto root = aw::YamlMap::load_file(c172_file);
  const auto cg = root.map("mass").array<3>("cg_m");
  const Eigen::Vector3d cg_m(cg[0], cg[1], cg[2]);
  AirframeParams p = read_airframe_params(root, cg_m);
  p.gear.reset();
  const PistonEngineParams e = p.propulsion.pistons.at(0);
  const Airframe with_engine(p);
  p.propulsion.pistons.clear();
  const Airframe without_engine(p);
  FlightCondition fc;
  fc.v_air_b_mps = Eigen::Vector3d(40.0, 0.0, 2.0);
  ControlInputs u;
  u.throttle = 0.8;
  std::vector<double> x(with_engine.state_size()), xdot(x.size());
  with_engine.initial_state_at(fc, u, x);
  const double omega = x[with_engine.propeller_state(0)];
  std::vector<double> x0(without_engine.state_size()), xdot0(x0.size());
  without_engine.initial_state_at(fc, u, x0);
  const Wrench a = with_engine.evaluate(fc, u, x, xdot);
  const Wrench b = without_engine.evaluate(fc, u, x0, xdot0);
  const PropellerOutput prop = piston_propeller(e, 0.8, 1.225, 40.0, omega);
  const Eigen::Vector3d thrust = prop.thrust_n * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d expected_moment = (e.thrust_line.position_m - cg_m).cross(thrust) -
                                          prop.engine_torque_nm * Eigen::Vector3d::UnitX();
  CHECK((a.force_b_n - b.force_b_n - thrust).norm() == doctest::Approx(0.0).scale(1.0));
  CHECK((a.moment_b_nm - b.moment_b_nm - expected_moment).norm() ==
        doctest::Approx(0.0).scale(1.0));
  CHECK(a.moment_b_nm.x() - b.moment_b_nm.x() < 0.0);
  CHECK(a.rotor_momentum_b_kgm2ps.x() == doctest::Approx(e.propeller.inertia_kgm2 * omega));
}
