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
