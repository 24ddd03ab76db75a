// Where a scenario's frames spend their time: each frame's wall time around
// Simulator::frame and the integrator's work in it, the heaviest first. Run from the
// repository root:
//
//   ./build/release/tests/bench/frame_profile data/scenarios/landing.yaml [rate_hz] [top] [runs]
//
// prints the `top` (default 20) frames of the scenario (at its own rate, or rate_hz > 0)
// with the most wall time (with runs > 1, each frame's least over that many runs of the
// deterministic scenario: what the frame costs without the host's interruptions), each with its
// start time, steps, right-hand sides, Jacobians computed and reused, Newton matrix setups,
// error-test failures, restarts and root returns; then the number of frames the integrator makes
// heavy (more than two steps or a Jacobian: bench_simulator's heavy_pct) and the number over 20 us.
// Wall times move with the host's load; the work columns do not.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "apps/scenario.hpp"
#include "apps/simulator.hpp"
#include "tests/bench/scenario_frames.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 5) {
    std::fprintf(stderr, "usage: %s SCENARIO.yaml [rate_hz] [top] [runs]\n", argv[0]);
    return 2;
  }
  try {
    aw::apps::Scenario scenario = aw::apps::load_scenario(argv[1]);
    const double rate_hz = argc > 2 ? std::stod(argv[2]) : 0.0;
    if (rate_hz > 0.0) scenario.rate_hz = rate_hz;
    const std::size_t top = argc > 3 ? std::stoul(argv[3]) : 20;
    const int runs = argc > 4 ? std::max(std::stoi(argv[4]), 1) : 1;
    const aw::apps::RunSetup setup = aw::apps::load_run_setup(scenario);
    std::vector<aw::bench::FrameCost> frames;
    for (int run = 0; run < runs; ++run) {
      aw::apps::Simulator sim(setup);
      aw::bench::start_scenario(sim);
      aw::bench::run_frames(sim, [&](const aw::bench::FrameCost& f) {
        const auto k = static_cast<std::size_t>(f.index);
        if (k >= frames.size()) {
          frames.push_back(f);
        } else if (f.work.steps != frames[k].work.steps ||
                   f.work.rhs_evaluations != frames[k].work.rhs_evaluations) {
          throw std::runtime_error("frame " + std::to_string(k) + " did other work in run " +
                                   std::to_string(run + 1) + ": the scenario is not deterministic");
        } else {
          frames[k].wall_s = std::min(frames[k].wall_s, f.wall_s);
        }
      });
    }
    if (frames.empty()) {
      std::printf("no frames\n");
      return 0;
    }
    const auto heavy = std::count_if(frames.begin(), frames.end(), aw::bench::heavy);
    const auto over =
        std::count_if(frames.begin(), frames.end(), [](const auto& f) { return f.wall_s > 20e-6; });
    std::sort(frames.begin(), frames.end(),
              [](const auto& a, const auto& b) { return a.wall_s > b.wall_s; });
    std::printf("%9s %9s %6s %5s %5s %6s %6s %7s %8s %5s\n", "t_s", "wall_us", "steps", "rhs",
                "jac", "reused", "setups", "errfail", "restarts", "roots");
    for (std::size_t i = 0; i < std::min(top, frames.size()); ++i) {
      const auto& f = frames[i];
      std::printf("%9.3f %9.1f %6ld %5ld %5ld %6ld %6ld %7ld %8ld %5ld\n", f.t_s, f.wall_s * 1e6,
                  f.work.steps, f.work.rhs_evaluations, f.work.jacobian_evaluations,
                  f.work.jacobians_reused, f.work.linear_solver_setups, f.work.error_test_failures,
                  f.work.reinits, f.work.root_returns);
    }
    std::printf("%zu frames at %g Hz: %ld heavy (%.2f %%), %ld over 20 us (%.2f %%)\n",
                frames.size(), scenario.rate_hz, static_cast<long>(heavy),
                100.0 * static_cast<double>(heavy) / static_cast<double>(frames.size()),
                static_cast<long>(over),
                100.0 * static_cast<double>(over) / static_cast<double>(frames.size()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "frame_profile: %s\n", e.what());
    return 1;
  }
  return 0;
}
