// Cost of one frame of the whole chain (apps::Simulator::frame: aircraft, washout,
// supervisor, limits, IK) over a scenario, as `aeroworks run --fast` computes it: the
// scenario's controls and events are applied before each frame, the frame's wall time is
// measured around Simulator::frame alone. Run from the repository root:
//
//   ./build/release/tests/bench/bench_simulator
//
// Each scenario runs at its own rate (argument 0: 40 Hz) and at 500 Hz (argument 500),
// where the same events are spread over 12.5 times as many frames.
//
// Counters: p50_us, p99_us, max_us (per-frame wall time over all frames of all
// iterations; a loaded machine shows its preemptions in max_us), p99_least_us (the p99
// over the scenario's frames of each frame's least wall time across the iterations: the
// runs are deterministic, so frame k does the same work in each, and a host's
// interruption, which seldom hits the same frame twice, drops out; 0 with one
// iteration, or if the work of a frame differed between iterations), over_20us_pct (the share
// of frames over 20 us), mean_us (mean wall time per frame), heavy_pct (the share of
// frames whose integration took more than two steps or a Jacobian: what the integrator,
// not the host, makes slow; it does not move with the load), and per run the
// integrator's steps, restarts, Jacobian evaluations (those computed; a restart that began
// with the last one is not one).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "apps/scenario.hpp"
#include "apps/simulator.hpp"
#include "tests/bench/scenario_frames.hpp"

namespace {

using namespace aw::apps;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// The benchmark's argument is the frame rate, Hz; 0 keeps the scenario's (40 Hz).
void run_scenario(benchmark::State& bench, const std::string& file) {
  Scenario scenario = load_scenario(file);
  if (bench.range(0) > 0) scenario.rate_hz = static_cast<double>(bench.range(0));
  const RunSetup setup = load_run_setup(scenario);
  std::vector<double> frame_s;
  std::vector<double> least_s;                      // per frame index, over the iterations
  std::vector<aw::aircraft::IntegratorStats> work;  // per frame index, the first iteration's
  bool same_work = true;
  long frames = 0;
  long restarts = 0;
  long steps = 0;
  long jacobians = 0;
  long setups = 0;
  long failures = 0;
  long heavy = 0;
  for (auto _ : bench) {
    bench.PauseTiming();
    Simulator sim(setup);  // the initial trim and the engage are not part of a frame
    aw::bench::start_scenario(sim);
    bench.ResumeTiming();
    frames += aw::bench::run_frames(sim, [&](const aw::bench::FrameCost& f) {
      frame_s.push_back(f.wall_s);
      const auto k = static_cast<std::size_t>(f.index);
      if (k >= least_s.size()) {
        least_s.push_back(f.wall_s);
        work.push_back(f.work);
      } else {
        least_s[k] = std::min(least_s[k], f.wall_s);
        same_work = same_work && work[k].steps == f.work.steps &&
                    work[k].rhs_evaluations == f.work.rhs_evaluations &&
                    work[k].jacobian_evaluations == f.work.jacobian_evaluations;
      }
      if (aw::bench::heavy(f)) ++heavy;
    });
    restarts += sim.integrator_stats().reinits;
    steps += sim.integrator_stats().steps;
    jacobians += sim.integrator_stats().jacobian_evaluations;
    setups += sim.integrator_stats().linear_solver_setups;
    failures += sim.integrator_stats().error_test_failures;
  }
  const auto runs = static_cast<double>(bench.iterations());
  bench.counters["p50_us"] = percentile(frame_s, 0.50) * 1e6;
  bench.counters["p99_us"] = percentile(frame_s, 0.99) * 1e6;
  bench.counters["max_us"] = percentile(frame_s, 1.0) * 1e6;
  bench.counters["p99_least_us"] =
      bench.iterations() > 1 && same_work ? percentile(least_s, 0.99) * 1e6 : 0.0;
  // The share of frames over the 20 us budget: a p99 under it needs this under 1 %.
  const auto over =
      std::count_if(frame_s.begin(), frame_s.end(), [](double s) { return s > 20e-6; });
  bench.counters["over_20us_pct"] = 100.0 * static_cast<double>(over) /
                                    static_cast<double>(std::max<std::size_t>(frame_s.size(), 1));
  double total_s = 0.0;
  for (const double s : frame_s) total_s += s;
  bench.counters["heavy_pct"] =
      100.0 * static_cast<double>(heavy) / static_cast<double>(std::max(frames, 1L));
  bench.counters["mean_us"] = total_s / static_cast<double>(std::max(frames, 1L)) * 1e6;
  bench.counters["restarts_per_run"] = static_cast<double>(restarts) / runs;
  bench.counters["steps_per_run"] = static_cast<double>(steps) / runs;
  bench.counters["jacobians_per_run"] = static_cast<double>(jacobians) / runs;
  bench.counters["setups_per_run"] = static_cast<double>(setups) / runs;
  bench.counters["error_fails_per_run"] = static_cast<double>(failures) / runs;
}

void BM_Frame_Takeoff(benchmark::State& bench) {
  run_scenario(bench, "data/scenarios/takeoff.yaml");
}
void BM_Frame_Cruise(benchmark::State& bench) {
  run_scenario(bench, "data/scenarios/cruise.yaml");
}
void BM_Frame_Roll(benchmark::State& bench) {
  run_scenario(bench, "data/scenarios/roll.yaml");
}
void BM_Frame_Landing(benchmark::State& bench) {
  run_scenario(bench, "data/scenarios/landing.yaml");
}
void BM_Frame_Vibrations(benchmark::State& bench) {
  run_scenario(bench, "data/scenarios/vibrations.yaml");
}

}  // namespace

BENCHMARK(BM_Frame_Takeoff)->Arg(0)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Frame_Cruise)->Arg(0)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Frame_Roll)->Arg(0)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Frame_Landing)->Arg(0)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Frame_Vibrations)->Arg(0)->Arg(500)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
