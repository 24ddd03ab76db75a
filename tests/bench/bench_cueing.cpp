// One frame of the classical washout (all six channels) with data/washout/classical.yaml,
// without and with the vestibular scoring of aircraft and cab motion.
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>

#include "cueing/classical_washout.hpp"
#include "cueing/cue_scoring.hpp"
#include "cueing/washout_params.hpp"

namespace {

using namespace aw::cueing;

WashoutParams classical(double fs) {
  return load_washout(std::string(AW_SOURCE_DIR) + "/data/washout/classical.yaml", fs);
}

// A varied but finite input so no branch is constant: a manoeuvre of sines on every axis.
WashoutInput input_at(long n) {
  const double t = static_cast<double>(n) / 40.0;
  WashoutInput in;
  in.f_head_b_mps2 = {1.5 * std::sin(0.7 * t), 0.8 * std::sin(1.3 * t),
                      -9.80665 + 0.5 * std::sin(3.1 * t)};
  in.omega_b_radps = {0.3 * std::sin(0.9 * t), 0.1 * std::sin(1.7 * t), 0.05 * std::sin(0.4 * t)};
  return in;
}

void BM_WashoutStep(benchmark::State& state) {
  const WashoutParams p = classical(40.0);
  WashoutState s = make_washout_state(p);
  long n = 0;
  for (auto _ : state) {
    const WashoutOutput out = washout_step(p, s, input_at(n++ % 4000));
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_WashoutStep);

void BM_WashoutStepScored(benchmark::State& state) {
  const WashoutParams p = classical(40.0);
  WashoutState s = make_washout_state(p);
  const VestibularModel model = make_vestibular_model(p.perception, p.sample_rate_hz);
  ScoringState scoring = make_scoring_state(model);
  long n = 0;
  for (auto _ : state) {
    const WashoutOutput out = washout_step(p, s, input_at(n++ % 4000));
    score_frame(model, p.perception, scoring, out);
    benchmark::DoNotOptimize(out);
  }
  benchmark::DoNotOptimize(scores(scoring, p.sample_period_s()));
}
BENCHMARK(BM_WashoutStepScored);

void BM_InputOnly(benchmark::State& state) {
  // The cost of making the input above, to subtract from the figures.
  long n = 0;
  for (auto _ : state) benchmark::DoNotOptimize(input_at(n++ % 4000));
}
BENCHMARK(BM_InputOnly);

}  // namespace

BENCHMARK_MAIN();
