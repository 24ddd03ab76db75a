// Trim speed: one F-16 level-flight trim, a 50-point airspeed sweep with continuation, and
// the linear modes about one trim.
#include <benchmark/benchmark.h>

#include "aircraft/trim.hpp"
#include "common/units.hpp"

namespace {

const aw::aircraft::Aircraft& f16() {
  static const aw::aircraft::Aircraft a =
      aw::aircraft::load_aircraft(AW_SOURCE_DIR "/data/aircraft/f16.yaml");
  return a;
}

aw::aircraft::TrimTarget level(double vt_fps) {
  aw::aircraft::TrimTarget t;
  t.airspeed_mps = vt_fps * aw::units::ft;
  t.altitude_m = 0.0;
  return t;
}

void BM_TrimOnePoint(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(aw::aircraft::trim(f16(), level(502.0)));
}
BENCHMARK(BM_TrimOnePoint)->Unit(benchmark::kMillisecond);

void BM_TrimSweep50(benchmark::State& state) {
  for (auto _ : state) {
    std::optional<aw::aircraft::TrimResult> previous;
    for (int i = 0; i < 50; ++i) {
      previous = aw::aircraft::trim(f16(), level(150.0 + 13.0 * i), previous);
    }
    benchmark::DoNotOptimize(previous);
  }
}
BENCHMARK(BM_TrimSweep50)->Unit(benchmark::kMillisecond);

void BM_Modes(benchmark::State& state) {
  const auto target = level(502.0);
  const auto r = aw::aircraft::trim(f16(), target);
  for (auto _ : state) benchmark::DoNotOptimize(aw::aircraft::linearise(f16(), target, r));
}
BENCHMARK(BM_Modes)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
