// Encoding one six-servo Set Multiple Targets frame.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>

#include "comms/maestro.hpp"

static void BM_SetMultipleTargets(benchmark::State& state) {
  std::array<std::uint16_t, 6> targets{6000, 6100, 5900, 6050, 5950, 6000};
  for (auto _ : state) {
    benchmark::DoNotOptimize(targets.data());
    auto frame = aw::comms::maestro::set_multiple_targets(0, targets);
    benchmark::DoNotOptimize(frame.data());
  }
}
BENCHMARK(BM_SetMultipleTargets);

BENCHMARK_MAIN();
