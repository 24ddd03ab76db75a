// Engines against their defining laws: the Stevens & Lewis power lag (its rules and the
// exponential it gives above 50 %), the F-16 thrust tables as printed, and the propeller
// relations T = C_T rho n^2 D^4, Q = C_P rho n^2 D^5 / 2 pi with torque balance.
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

PistonEngineParams c172_engine() {
  const auto root = aw::YamlMap::load_file(c172_file);
  return read_propulsion_params(root.map("propulsion")).pistons.at(0);
}

}  // namespace

TEST_CASE("static propeller: torque balance and thrust in closed form from the table ends") {
  // At V = 0 the advance ratio is 0: C_T = 0.073 and C_P = 0.066 (prop_75in2f.xml, J = 0).
  // Full throttle at sea level, constant torque Q = P_max / omega_rated; balance with
  // Q = C_P rho n^2 D^5 / (2 pi) gives n; then T = C_T rho n^2 D^4.
  const PistonEngineParams e = c172_engine();
  const double rho = 1.225;
  const double d = 75.0 * units::inch;
  CHECK(e.max_power_w == doctest::Approx(160.0 * 745.69987));  // 160 hp
  CHECK(e.rated_speed_radps == doctest::Approx(2700.0 * 2.0 * std::numbers::pi / 60.0));
  const double q_engine = e.max_power_w / e.rated_speed_radps;
  const double n2 = q_engine * 2.0 * std::numbers::pi / (0.066 * rho * std::pow(d, 5));
  const double omega = 2.0 * std::numbers::pi * std::sqrt(n2);
  const PropellerOutput at = piston_propeller(e, 1.0, rho, 0.0, omega);
  CHECK(at.engine_torque_nm == doctest::Approx(q_engine));
  CHECK(at.speed_rate_radps2 ==
        doctest::Approx(0.0).epsilon(1e-9).scale(q_engine / e.propeller.inertia_kgm2));
  CHECK(at.thrust_n == doctest::Approx(0.073 * rho * n2 * std::pow(d, 4)));
  // The model's own equilibrium search finds the same speed.
  const auto root = aw::YamlMap::load_file(c172_file);
  const auto cg = root.map("mass").array<3>("cg_m");
  const Airframe c172(read_airframe_params(root, {cg[0], cg[1], cg[2]}));
  std::vector<double> x(c172.state_size());
  ControlInputs u;
  u.throttle = 1.0;
  c172.initial_state_at(FlightCondition{}, u, x);
  CHECK(x[c172.propeller_state(0)] == doctest::Approx(omega).epsilon(1e-9));
}

TEST_CASE("propeller spin-up from rest follows omega_inf tanh(t sqrt(Q k) / I)") {
  // At V = 0, I dw/dt = Q - k w^2 with k = C_P rho D^5 / (8 pi^3): a Riccati equation.
  const PistonEngineParams e = c172_engine();
  const double rho = 1.225;
  const double d = e.propeller.diameter_m;
  const double q = piston_propeller(e, 1.0, rho, 0.0, 0.0).engine_torque_nm;
  const double k = 0.066 * rho * std::pow(d, 5) / (8.0 * std::pow(std::numbers::pi, 3));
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

TEST_CASE("engine power falls with density by the Gagg-Ferrar law and rises with throttle") {
  const PistonEngineParams e = c172_engine();
  const double rated = e.rated_speed_radps;
  const double full = piston_shaft_power_w(e, 1.0, 1.225, rated);
  CHECK(full == doctest::Approx(160.0 * 745.69987));
  CHECK(piston_shaft_power_w(e, 1.0, 0.6125, rated) / full == doctest::Approx(0.5 - 0.5 / 7.55));
  CHECK(piston_shaft_power_w(e, 0.0, 1.225, rated) / full == doctest::Approx(0.1));
  CHECK(piston_shaft_power_w(e, std::nan(""), 1.225, rated) / full == doctest::Approx(0.1));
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
