// Simulated seconds per wall-clock second of the aircraft core: CVODE (Adams, tolerances
// 1e-8 from the data file) integrating a bare rigid body, with outputs taken at 40 Hz as
// the simulator's frame loop does (advance_to, then state()).
//
//   ./build/release/tests/bench/bench_aircraft_core
//
// The "x_real_time" counter is simulated seconds per wall second.
#include <benchmark/benchmark.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <random>
#include <span>
#include <string>

#include "aircraft/aircraft_params.hpp"
#include "aircraft/cvode_handles.hpp"
#include "aircraft/dense_lu.hpp"
#include "aircraft/simulation.hpp"

namespace {

using namespace aw::aircraft;

constexpr double frame_s = 1.0 / 40.0;
constexpr int frames_per_run = 40 * 100;  // 100 simulated seconds

AircraftParams load(const char* name) {
  return load_aircraft(std::string(AW_SOURCE_DIR) + "/data/aircraft/" + name).params;
}

// change_controls: a different control input every frame, so CVODE restarts at every
// frame boundary (the cost of a discontinuity at each frame).
void run(benchmark::State& bench, const AircraftParams& params, const InitialCondition& ic,
         bool change_controls = false) {
  EnvironmentSettings env;
  env.ground_elevation_m = -1e7;  // nothing to hit: every run lasts its 100 s
  double simulated_s = 0.0;
  long steps = 0;
  long rhs = 0;
  for (auto _ : bench) {
    Simulation sim(params, nullptr, ic, env);
    ControlInputs controls;
    for (int k = 1; k <= frames_per_run; ++k) {
      if (change_controls) controls.elevator = (k % 2 == 0) ? 0.1 : -0.1;
      sim.advance_to(k * frame_s, controls);
      benchmark::DoNotOptimize(sim.state());
    }
    simulated_s += sim.time_s();
    steps += sim.stats().steps;
    rhs += sim.stats().rhs_evaluations;
  }
  bench.counters["x_real_time"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
  bench.counters["steps_per_sim_s"] = static_cast<double>(steps) / simulated_s;
  bench.counters["rhs_per_step"] = static_cast<double>(rhs) / static_cast<double>(steps);
}

InitialCondition tumbling() {
  InitialCondition ic;
  ic.position = {0.8, 0.2, 3000.0};
  ic.attitude = {0.1, 0.2, 0.3};
  ic.velocity_mps = {60.0, 0.0, 0.0};
  ic.omega_b_radps = {0.4, 1.1, -0.7};  // about 1 rad/s, near the intermediate axis: tumbles
  return ic;
}

InitialCondition falling() {
  InitialCondition ic;
  ic.position = {0.8, 0.2, 3000.0};
  ic.velocity_mps = {60.0, 0.0, 0.0};
  return ic;
}

void BM_TumblingRigidBody_FlatEarth(benchmark::State& bench) {
  run(bench, load("rigid-body-flat.yaml"), tumbling());
}
void BM_TumblingRigidBody_Wgs84(benchmark::State& bench) {
  run(bench, load("rigid-body.yaml"), tumbling());
}
void BM_TumblingRigidBody_FlatEarth_RestartEveryFrame(benchmark::State& bench) {
  run(bench, load("rigid-body-flat.yaml"), tumbling(), true);
}
void BM_FreeFall_FlatEarth(benchmark::State& bench) {
  run(bench, load("rigid-body-flat.yaml"), falling());
}
void BM_FreeFall_Wgs84(benchmark::State& bench) {
  run(bench, load("rigid-body.yaml"), falling());
}

// The floor: CVODE alone on the same tumbling body (flat Earth, 13 states, Adams, 1e-8,
// output at 40 Hz) with a minimal right-hand side written straight on the arrays, no
// model, no wrappers, no root function, at Adams' highest order given as the argument
// (CVODE's default 12, and the 6 that Simulation uses). The gap to
// BM_TumblingRigidBody_FlatEarth is what the model, the outputs and the events cost.
struct BareBody {
  Eigen::Matrix3d j;
  Eigen::Matrix3d j_inv;
};

int bare_rhs(sunrealtype, N_Vector y, N_Vector ydot, void* user) {
  const auto* b = static_cast<const BareBody*>(user);
  const double* x = N_VGetArrayPointer(y);
  double* d = N_VGetArrayPointer(ydot);
  const Eigen::Vector3d v(x[3], x[4], x[5]);
  const Eigen::Quaterniond q(x[6], x[7], x[8], x[9]);
  const Eigen::Vector3d w(x[10], x[11], x[12]);
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  const Eigen::Vector3d pdot = r * v;
  const Eigen::Vector3d vdot = r.transpose().col(2) * 9.80665 - w.cross(v);
  const Eigen::Vector3d wdot = b->j_inv * (-w.cross(b->j * w));
  const Eigen::Quaterniond qdot(0.0, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z());
  const Eigen::Quaterniond qd = q * qdot;
  for (int i = 0; i < 3; ++i) {
    d[i] = pdot[i];
    d[3 + i] = vdot[i];
    d[10 + i] = wdot[i];
  }
  d[6] = qd.w();
  d[7] = qd.x();
  d[8] = qd.y();
  d[9] = qd.z();
  return 0;
}

int weights_1e8(N_Vector y, N_Vector ewt, void* /*user*/) {
  const std::span<const double> x(N_VGetArrayPointer(y), static_cast<std::size_t>(N_VGetLength(y)));
  const std::span<double> w(N_VGetArrayPointer(ewt), x.size());
  return state_error_weights(x, 1e-8, 1e-8, w) ? 0 : -1;
}

void BM_CvodeAlone_TumblingBody(benchmark::State& bench) {
  const AircraftParams params = load("rigid-body-flat.yaml");
  const InitialCondition ic = tumbling();
  BareBody body{params.mass.inertia_kgm2, params.mass.inertia_kgm2.inverse()};
  double simulated_s = 0.0;
  for (auto _ : bench) {
    SunContext context = make_context();
    SunVector y = make_serial_vector(13, context.get());
    double* x = N_VGetArrayPointer(y.get());
    const Eigen::Quaterniond q = quaternion_from_euler(ic.attitude);
    const Eigen::Vector3d v = q.toRotationMatrix().transpose() * ic.velocity_mps;
    const double init[13] = {0,
                             0,
                             -ic.position.alt_m,
                             v.x(),
                             v.y(),
                             v.z(),
                             q.w(),
                             q.x(),
                             q.y(),
                             q.z(),
                             ic.omega_b_radps.x(),
                             ic.omega_b_radps.y(),
                             ic.omega_b_radps.z()};
    for (int i = 0; i < 13; ++i) x[i] = init[i];
    CvodeMemory cvode(check_ptr(CVodeCreate(CV_ADAMS, context.get()), "CVodeCreate"));
    check(CVodeInit(cvode.get(), bare_rhs, 0.0, y.get()), "CVodeInit");
    // The error weights Simulation uses (state_error_weights), at 1e-8.
    check(CVodeWFtolerances(cvode.get(), weights_1e8), "CVodeWFtolerances");
    check(CVodeSetUserData(cvode.get(), &body), "CVodeSetUserData");
    check(CVodeSetMaxOrd(cvode.get(), static_cast<int>(bench.range(0))), "CVodeSetMaxOrd");
    SunNonlinearSolver nls(
        check_ptr(SUNNonlinSol_FixedPoint(y.get(), 0, context.get()), "SUNNonlinSol_FixedPoint"));
    check(CVodeSetNonlinearSolver(cvode.get(), nls.get()), "CVodeSetNonlinearSolver");
    double t = 0.0;
    for (int k = 1; k <= frames_per_run; ++k) {
      check(CVode(cvode.get(), k * frame_s, y.get(), &t, CV_NORMAL), "CVode");
      benchmark::DoNotOptimize(x[0]);
    }
    cvode.reset();
    simulated_s += t;
  }
  bench.counters["x_real_time"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}

// One Newton setup and solve of BDF, as CVLS does them, for the SportStar's 18 states:
// M = saved J copied (SUNMatCopy), M = I - gamma M (SUNMatScaleAddI), LU (setup), then a
// solve. Arg 0: SUNDIALS' dense matrix and solver; arg 1: dense_lu.hpp's.
void BM_NewtonSetupDense(benchmark::State& bench) {
  constexpr sunindextype n = 18;
  const bool ours = bench.range(0) == 1;
  const SunContext context = make_context();
  SunMatrix saved;
  SunMatrix m;
  SunLinearSolver solver;
  const SunVector x = make_serial_vector(n, context.get());
  const SunVector b = make_serial_vector(n, context.get());
  if (ours) {
    saved = make_dense_matrix(n, context.get());
    m = make_dense_matrix(n, context.get());
    solver = make_dense_lu_solver(n, context.get());
  } else {
    saved = SunMatrix(SUNDenseMatrix(n, n, context.get()));
    m = SunMatrix(SUNDenseMatrix(n, n, context.get()));
    solver = SunLinearSolver(SUNLinSol_Dense(x.get(), m.get(), context.get()));
  }
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (sunindextype j = 0; j < n; ++j) {
    for (sunindextype i = 0; i < n; ++i) SM_ELEMENT_D(saved.get(), i, j) = 50.0 * u(rng);
  }
  N_VConst(1.0, b.get());
  check(SUNLinSolInitialize(solver.get()), "SUNLinSolInitialize");
  for (auto _ : bench) {
    SUNMatCopy(saved.get(), m.get());
    SUNMatScaleAddI(-0.01, m.get());
    benchmark::DoNotOptimize(SUNLinSolSetup(solver.get(), m.get()));
    benchmark::DoNotOptimize(SUNLinSolSolve(solver.get(), m.get(), x.get(), b.get(), 0.0));
  }
}

}  // namespace

BENCHMARK(BM_NewtonSetupDense)->Arg(0)->Arg(1);
BENCHMARK(BM_CvodeAlone_TumblingBody)->Arg(12)->Arg(6)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TumblingRigidBody_FlatEarth)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TumblingRigidBody_Wgs84)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TumblingRigidBody_FlatEarth_RestartEveryFrame)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FreeFall_FlatEarth)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FreeFall_Wgs84)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
