// Flight controls: limits (asymmetric as JSBSim's aerosurface_scale), trim before the
// limit, NaN to neutral, and first-order actuator lags as force-model states.
#include "aircraft/controls.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "aircraft/airframe.hpp"
#include "common/units.hpp"

using namespace aw::aircraft;
namespace units = aw::units;

namespace {

ControlsParams c172_controls() {
  const auto root =
      aw::YamlMap::load_file(std::string(AW_SOURCE_DIR) + "/data/aircraft/c172p.yaml");
  return read_controls_params(root.map("controls"));
}

}  // namespace

TEST_CASE("unit commands map onto asymmetric deflection limits") {
  const ControlsParams p = c172_controls();
  ControlInputs u;
  u.elevator = 1.0;
  u.aileron = -0.5;
  u.rudder = 2.0;  // beyond full: limited
  u.flaps_deg = 45.0;
  SurfaceDeflections d = commanded_deflections(p, u);
  CHECK(d[Surface::elevator] == doctest::Approx(23.0 * units::deg));
  CHECK(d[Surface::aileron] == doctest::Approx(-7.5 * units::deg));
  CHECK(d[Surface::rudder] == doctest::Approx(16.0 * units::deg));
  CHECK(d[Surface::flaps] == doctest::Approx(30.0 * units::deg));
  u.elevator = -1.0;
  u.aileron = 1.0;
  d = commanded_deflections(p, u);
  CHECK(d[Surface::elevator] == doctest::Approx(-28.0 * units::deg));
  CHECK(d[Surface::aileron] == doctest::Approx(20.0 * units::deg));
}

TEST_CASE("pitch trim adds to the elevator before the limit") {
  const ControlsParams p = c172_controls();
  ControlInputs u;
  u.elevator = 0.5;
  u.pitch_trim = -0.25;
  CHECK(commanded_deflections(p, u)[Surface::elevator] ==
        doctest::Approx((11.5 - 5.75) * units::deg));
  u.elevator = 1.0;
  u.pitch_trim = 1.0;
  CHECK(commanded_deflections(p, u)[Surface::elevator] == doctest::Approx(23.0 * units::deg));
}

TEST_CASE("NaN commands read as neutral surfaces") {
  const ControlsParams p = c172_controls();
  ControlInputs u;
  u.elevator = std::nan("");
  u.rudder = std::nan("");
  u.flaps_deg = std::nan("");
  const SurfaceDeflections d = commanded_deflections(p, u);
  CHECK(d[Surface::elevator] == 0.0);
  CHECK(d[Surface::rudder] == 0.0);
  CHECK(d[Surface::flaps] == 0.0);
}

TEST_CASE("a lagged flap follows 30 (1 - exp(-t / 1.5)) degrees") {
  const auto root =
      aw::YamlMap::load_file(std::string(AW_SOURCE_DIR) + "/data/aircraft/c172p.yaml");
  AirframeParams params = read_airframe_params(root, Eigen::Vector3d::Zero());
  params.gear.reset();
  params.propulsion.pistons.clear();
  const Airframe a(params);
  REQUIRE(a.state_size() == 2);  // the flap and the alpha-rate filter
  std::vector<double> x(2, 0.0), xdot(2);
  ControlInputs u;
  u.flaps_deg = 30.0;
  FlightCondition fc;
  const double dt = 1e-3;
  for (int i = 0; i < 3000; ++i) {  // Heun's method to 3 s
    std::vector<double> x1 = x, k1(2), k2(2);
    a.evaluate(fc, u, x, k1);
    for (std::size_t j = 0; j < 2; ++j) x1[j] = x[j] + dt * k1[j];
    a.evaluate(fc, u, x1, k2);
    for (std::size_t j = 0; j < 2; ++j) x[j] += 0.5 * dt * (k1[j] + k2[j]);
  }
  CHECK(x[0] == doctest::Approx(30.0 * units::deg * (1.0 - std::exp(-2.0))).epsilon(1e-5));
}

TEST_CASE("bad control data names file, line and key") {
  const auto m = aw::YamlMap::load_string(
      "elevator: {max_deg: 25, time_constant_s: 0}\naileron: {max_deg: 21.5, time_constant_s: 0}\n"
      "rudder: {max_deg: -30, time_constant_s: 0}\n",
      "controls.yaml");
  CHECK_THROWS_WITH_AS(read_controls_params(m),
                       doctest::Contains("controls.yaml:3: rudder.max_deg: must lie in [0, 90]"),
                       aw::YamlError);
}
