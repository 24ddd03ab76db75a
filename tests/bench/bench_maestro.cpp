// Encoding Maestro frames: the per-frame cost of the serial output stage. Encoding writes
// into a fixed std::array (no allocation), so it should take a few nanoseconds.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>

#include "comms/maestro.hpp"

namespace maestro = aw::comms::maestro;

// The thesis's 15-byte frame: six servos from channel 0 (thesis 8.2.1).
static void BM_SetMultipleTargets(benchmark::State& state) {
  std::array<maestro::Target, 6> targets{
      maestro::Target::quarter_us(6000), maestro::Target::quarter_us(6100),
      maestro::Target::quarter_us(5900), maestro::Target::quarter_us(6050),
      maestro::Target::quarter_us(5950), maestro::Target::quarter_us(6000)};
  for (auto _ : state) {
    benchmark::DoNotOptimize(targets.data());
    auto frame = maestro::set_multiple_targets(0, targets);
    benchmark::DoNotOptimize(frame.bytes.data());
  }
}
BENCHMARK(BM_SetMultipleTargets);

// Six Set Target frames, the Micro Maestro 6's way of moving six servos.
static void BM_SixSetTargets(benchmark::State& state) {
  const maestro::Target target = maestro::Target::quarter_us(6000);
  for (auto _ : state) {
    for (std::uint8_t ch = 0; ch < 6; ++ch) {
      auto frame = maestro::set_target(ch, target);
      benchmark::DoNotOptimize(frame.bytes.data());
    }
  }
}
BENCHMARK(BM_SixSetTargets);

// Converting six pulse widths to validated targets, then encoding the frame.
static void BM_PulseWidthsToFrame(benchmark::State& state) {
  std::array<double, 6> pulses_us{1500.0, 1525.25, 1474.75, 1512.5, 1487.5, 1500.0};
  for (auto _ : state) {
    benchmark::DoNotOptimize(pulses_us.data());
    std::array<maestro::Target, 6> targets{
        maestro::Target::pulse_us(pulses_us[0]), maestro::Target::pulse_us(pulses_us[1]),
        maestro::Target::pulse_us(pulses_us[2]), maestro::Target::pulse_us(pulses_us[3]),
        maestro::Target::pulse_us(pulses_us[4]), maestro::Target::pulse_us(pulses_us[5])};
    auto frame = maestro::set_multiple_targets(0, targets);
    benchmark::DoNotOptimize(frame.bytes.data());
  }
}
BENCHMARK(BM_PulseWidthsToFrame);

BENCHMARK_MAIN();
