// Cost of one force-model evaluation (one right-hand-side call's share of the aircraft's
// forces): the C172P in cruise (wind-axis build-up with ground-effect tables, piston engine
// and propeller, gear above the runway), the C172P rolling on its gear, and the F-16 in
// level flight (2-D textbook tables, jet power lag). Run from the repository root.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "aircraft/airframe.hpp"
#include "common/units.hpp"

namespace {

using namespace aw::aircraft;

Airframe load(const std::string& name) {
  const auto root = aw::YamlMap::load_file("data/aircraft/" + name + ".yaml");
  const auto cg = root.map("mass").array<3>("cg_m");
  return Airframe(read_airframe_params(root, Eigen::Vector3d(cg[0], cg[1], cg[2])));
}

void run(benchmark::State& state, const Airframe& a, const FlightCondition& fc,
         const ControlInputs& u) {
  std::vector<double> x(a.state_size()), xdot(a.state_size());
  a.initial_state_at(fc, u, x);
  for (auto _ : state) {
    Wrench w = a.evaluate(fc, u, x, xdot);
    benchmark::DoNotOptimize(w);
    benchmark::DoNotOptimize(xdot.data());
  }
}

FlightCondition cruise(double speed_mps, double alpha_rad, double altitude_m) {
  FlightCondition fc;
  fc.altitude_m = fc.height_agl_m = altitude_m;
  fc.v_air_b_mps = speed_mps * Eigen::Vector3d(std::cos(alpha_rad), 0.0, std::sin(alpha_rad));
  fc.v_ned_mps = Eigen::Vector3d(speed_mps, 0.0, 0.0);
  fc.omega_b_radps = Eigen::Vector3d(0.01, -0.005, 0.002);
  return fc;
}

void BM_C172P_cruise(benchmark::State& state) {
  const Airframe a = load("c172p");
  ControlInputs u;
  u.throttle = 0.7;
  u.elevator = -0.05;
  run(state, a, cruise(55.0, 0.03, 1500.0), u);
}
BENCHMARK(BM_C172P_cruise);

void BM_C172P_ground_roll(benchmark::State& state) {
  const Airframe a = load("c172p");
  const auto& gear = *a.params().gear;
  FlightCondition fc = cruise(20.0, 0.0, 0.0);
  // CG low enough for the three wheels to be pressed in.
  fc.altitude_m = fc.height_agl_m = gear.points.at(1).position_m.z() - a.params().cg_m.z() - 0.05;
  ControlInputs u;
  u.throttle = 1.0;
  run(state, a, fc, u);
}
BENCHMARK(BM_C172P_ground_roll);

void BM_F16_level(benchmark::State& state) {
  const Airframe a = load("f16");
  ControlInputs u;
  u.throttle = 0.137;
  u.elevator = -0.756 / 25.0;
  run(state, a, cruise(500.0 * aw::units::ft, 2.14 * aw::units::deg, 0.0), u);
}
BENCHMARK(BM_F16_level);

}  // namespace

BENCHMARK_MAIN();
