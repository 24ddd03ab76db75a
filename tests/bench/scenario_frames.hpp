// A scenario's frames through apps::Simulator::frame, as `aeroworks run --fast` makes
// them: the scenario's controls sampled at each frame's start, its events since the
// last frame applied before it. Shared by bench_simulator and frame_profile.
#pragma once

#include <chrono>
#include <cstdint>

#include "apps/scenario.hpp"
#include "apps/simulator.hpp"

namespace aw::bench {

// What one frame cost: its wall time around Simulator::frame alone, and the integrator's
// work in it (the difference of its counters across the frame).
struct FrameCost {
  std::int64_t index = 0;
  double t_s = 0.0;
  double wall_s = 0.0;
  aircraft::IntegratorStats work;
};

// What the integrator, not the host, makes slow: more than two steps or a Jacobian.
inline bool heavy(const FrameCost& f) {
  return f.work.steps > 2 || f.work.jacobian_evaluations > 0;
}

inline aircraft::IntegratorStats difference(const aircraft::IntegratorStats& after,
                                            const aircraft::IntegratorStats& before) {
  aircraft::IntegratorStats d;
  d.steps = after.steps - before.steps;
  d.rhs_evaluations = after.rhs_evaluations - before.rhs_evaluations;
  d.jacobian_evaluations = after.jacobian_evaluations - before.jacobian_evaluations;
  d.jacobians_reused = after.jacobians_reused - before.jacobians_reused;
  d.linear_solver_setups = after.linear_solver_setups - before.linear_solver_setups;
  d.error_test_failures = after.error_test_failures - before.error_test_failures;
  d.reinits = after.reinits - before.reinits;
  d.root_returns = after.root_returns - before.root_returns;
  d.frames_repeated = after.frames_repeated - before.frames_repeated;
  d.method_switches = after.method_switches - before.method_switches;
  return d;
}

// Engages a new simulator and applies its scenario's events at t <= 0, as the run does
// before its first frame.
inline void start_scenario(apps::Simulator& sim) {
  sim.engage();
  for (const apps::Event& e : apps::events_between(sim.setup().scenario, -1.0, 0.0)) sim.apply(e);
}

// Runs `sim` (started) through its scenario, calling on_frame(FrameCost) after each
// frame; stops early at a frozen state. Returns the frames run.
template <class OnFrame>
std::int64_t run_frames(apps::Simulator& sim, OnFrame&& on_frame) {
  const apps::Scenario& sc = sim.setup().scenario;
  const std::int64_t frames = apps::frame_count(sc.duration_s, sc.rate_hz);
  std::int64_t k = 0;
  for (; k < frames && !sim.last().frozen; ++k) {
    const double t = apps::frame_start_s(k, sc.rate_hz);
    const double t_before = k == 0 ? 0.0 : apps::frame_start_s(k - 1, sc.rate_hz);
    const aircraft::ControlInputs controls = apps::controls_at(sc, t);
    for (const apps::Event& e : apps::events_between(sc, t_before, t)) sim.apply(e);
    const aircraft::IntegratorStats before = sim.integrator_stats();
    const auto start = std::chrono::steady_clock::now();
    sim.frame(controls);  // it changes the simulator: not optimised away
    const auto stop = std::chrono::steady_clock::now();
    on_frame(FrameCost{k, t, std::chrono::duration<double>(stop - start).count(),
                       difference(sim.integrator_stats(), before)});
  }
  return k;
}

}  // namespace aw::bench
