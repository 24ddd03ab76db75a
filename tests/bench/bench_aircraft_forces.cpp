// Cost of one force-model evaluation (one right-hand-side call's share of the aircraft's
// forces): the C172P in cruise (wind-axis build-up with ground-effect tables, piston engine
// and propeller, gear above the runway), the C172P rolling on its gear, and the F-16 in
// level flight (2-D textbook tables, jet power lag); and a whole right-hand side of the
// SportStar in the air and on its gear. Run from the repository root.
//
// BM_C172P_cruise_3600s flies the C172P for 3600 simulated seconds with outputs at 40 Hz
// (advance_to, then state(), as the frame loop does) from a wings-level trim at 55 m/s,
// 1500 m; counters: x_real_time (simulated seconds per wall second), steps and
// right-hand-side evaluations per simulated second.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "aircraft/airframe.hpp"
#include "aircraft/atmosphere.hpp"
#include "aircraft/equations_of_motion.hpp"
#include "aircraft/simulation.hpp"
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

// One whole right-hand side on the integrator's vector (state_derivative, as CVODE calls
// it): WGS-84 position to geodetic and the local frame, air data, gravity and Earth rate,
// the force model and the rigid-body equations. The SportStar at 40 m/s, 500 m up, and
// rolling at 20 m/s with its three wheels pressed 3 cm into the runway.
void right_hand_side(benchmark::State& state, double height_m, double speed_mps) {
  const Aircraft a = load_aircraft("data/aircraft/sportstar.yaml");
  const auto& airframe = dynamic_cast<const Airframe&>(*a.forces);  // the file's force model
  const auto& gear = *airframe.params().gear;
  InitialCondition ic;
  ic.position = {49.15 * aw::units::deg, 16.69 * aw::units::deg, 237.0};
  ic.position.alt_m += height_m > 0.0
                           ? height_m
                           : gear.points.at(1).position_m.z() - airframe.params().cg_m.z() - 0.03;
  ic.attitude.yaw_rad = 276.0 * aw::units::deg;
  ic.velocity_axes = InitialCondition::VelocityAxes::body;
  ic.velocity_mps = Eigen::Vector3d(speed_mps, 0.0, 0.5);
  ic.omega_b_radps = Eigen::Vector3d(0.01, -0.005, 0.002);
  EnvironmentSettings ground;
  ground.ground_elevation_m = 237.0;
  ControlInputs u;
  u.throttle = 0.7;
  const Simulation sim(a.params, a.forces, ic, ground, u);
  std::vector<double> x(rigid_body_state_size + a.forces->state_size());
  std::vector<double> xdot(x.size());
  pack_state(sim.rigid_body_state(), x);
  std::copy(sim.model_state().begin(), sim.model_state().end(), x.begin() + rigid_body_state_size);
  for (auto _ : state) {
    state_derivative(a.params, a.forces.get(), sim.environment(), 0.0, x, u, xdot);
    benchmark::DoNotOptimize(xdot.data());
  }
  // Body-axis vertical acceleration: near g in the air, the tyres' push on the ground.
  state.counters["w_dot_mps2"] = xdot[5];
}
void BM_SportStar_rhs_air(benchmark::State& state) {
  right_hand_side(state, 500.0, 40.0);
}
BENCHMARK(BM_SportStar_rhs_air);
void BM_SportStar_rhs_ground(benchmark::State& state) {
  right_hand_side(state, 0.0, 20.0);
}
BENCHMARK(BM_SportStar_rhs_ground);

// Trim of wings-level flight at speed v and altitude h (theta = alpha, zero sideslip):
// Newton on (alpha, elevator, throttle, aileron, rudder) for zero X and Z force and zero
// moments (the propeller's torque needs some aileron and rudder), with finite-difference
// Jacobians. The small side force the rudder leaves is not trimmed.
struct LevelTrim {
  double alpha_rad = 0.03;
  ControlInputs controls;
};

LevelTrim trim_level(const Aircraft& aircraft, double v_mps, double h_m) {
  using Vector5 = Eigen::Matrix<double, 5, 1>;
  const ForceModel& f = *aircraft.forces;
  const double weight_n = aircraft.params.mass.mass_kg * aw::units::g0;
  auto controls_of = [](const Vector5& z) {
    ControlInputs u;
    u.elevator = z[1];
    u.throttle = z[2];
    u.aileron = z[3];
    u.rudder = z[4];
    return u;
  };
  auto residual = [&](const Vector5& z) {
    FlightCondition fc;
    fc.altitude_m = fc.height_agl_m = h_m;
    fc.air = air_state(aircraft.params.atmosphere, h_m);
    fc.v_air_b_mps = v_mps * Eigen::Vector3d(std::cos(z[0]), 0.0, std::sin(z[0]));
    const ControlInputs u = controls_of(z);
    std::vector<double> x(f.state_size()), xdot(f.state_size());
    f.initial_state_at(fc, u, x);
    const Wrench w = f.evaluate(fc, u, x, xdot);
    Vector5 r;
    r << w.force_b_n.x() - weight_n * std::sin(z[0]), w.force_b_n.z() + weight_n * std::cos(z[0]),
        w.moment_b_nm.y(), w.moment_b_nm.x(), w.moment_b_nm.z();
    return r;
  };
  Vector5 z;
  z << 0.03, 0.0, 0.6, 0.0, 0.0;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const Vector5 r = residual(z);
    Eigen::Matrix<double, 5, 5> j;
    for (int k = 0; k < 5; ++k) {
      Vector5 dz = z;
      dz[k] += 1e-6;
      j.col(k) = (residual(dz) - r) / 1e-6;
    }
    z -= j.lu().solve(r);
  }
  LevelTrim t;
  t.alpha_rad = z[0];
  t.controls = controls_of(z);
  return t;
}

void cruise_3600s(benchmark::State& state, IntegratorParams integrator) {
  Aircraft c172 = load_aircraft("data/aircraft/c172p.yaml");
  c172.params.integrator = integrator;
  const double v = 55.0;
  const double h = 1500.0;
  const LevelTrim trim = trim_level(c172, v, h);
  InitialCondition ic;
  ic.position.alt_m = h;
  ic.velocity_axes = InitialCondition::VelocityAxes::body;
  ic.velocity_mps = v * Eigen::Vector3d(std::cos(trim.alpha_rad), 0.0, std::sin(trim.alpha_rad));
  ic.omega_b_radps = Eigen::Vector3d::Zero();
  ic.attitude.pitch_rad = trim.alpha_rad;
  constexpr double frame_s = 1.0 / 40.0;
  constexpr int frames = 40 * 3600;
  double simulated_s = 0.0;
  long steps = 0;
  long rhs = 0;
  double final_alt_m = 0.0;
  for (auto _ : state) {
    Simulation sim(c172.params, c172.forces, ic, {}, trim.controls);
    for (int k = 1; k <= frames; ++k) {
      sim.advance_to(k * frame_s, trim.controls);
      benchmark::DoNotOptimize(sim.state());
    }
    simulated_s += sim.time_s();
    steps += sim.stats().steps;
    rhs += sim.stats().rhs_evaluations;
    final_alt_m = sim.state().position.alt_m;
  }
  state.counters["x_real_time"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  state.counters["steps_per_sim_s"] = static_cast<double>(steps) / simulated_s;
  state.counters["rhs_per_sim_s"] = static_cast<double>(rhs) / simulated_s;
  state.counters["alpha_trim_deg"] = aw::units::to_deg(trim.alpha_rad);
  state.counters["throttle_trim"] = trim.controls.throttle;
  state.counters["aileron_trim"] = trim.controls.aileron;
  state.counters["alt_after_3600s_m"] = final_alt_m;
}
// With the integrator of the data file (BDF, 1e-6: what the gear needs on the ground) and
// with Adams at the same tolerances (enough in the air).
void BM_C172P_cruise_3600s(benchmark::State& state) {
  cruise_3600s(state, load_aircraft("data/aircraft/c172p.yaml").params.integrator);
}
BENCHMARK(BM_C172P_cruise_3600s)->Unit(benchmark::kMillisecond)->Iterations(2);

void BM_C172P_cruise_3600s_adams(benchmark::State& state) {
  IntegratorParams adams;
  adams.method = IntegrationMethod::adams;
  adams.rtol = adams.atol = 1e-6;
  cruise_3600s(state, adams);
}
BENCHMARK(BM_C172P_cruise_3600s_adams)->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();
