// DDS publish-to-receive latency on loopback (data/dds/loopback.xml) between two processes.
// A forked child publishes at 40 Hz and at 1 kHz; the parent wakes on a waitset, takes the
// sample and measures its reception time minus the writer's source timestamp (both
// processes read the same CLOCK_REALTIME). Reported: p50, p99 and the maximum, for the
// best-effort AircraftState stream and the reliable ControlInput stream, with the number of
// samples taken (keep-last-1 readers: one overwritten before it was taken is not counted).
//
// usage: bench_dds [seconds per run, default 1]
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "comms/dds/endpoint.hpp"

namespace dds = aw::comms::dds;
using namespace std::chrono_literals;

namespace {

dds::DdsConfig bench_config(const std::string& run) {
  dds::DdsConfig c;
  c.domain_id = static_cast<dds_domainid_t>(100 + getppid() % 100);
  c.partition = "aw-bench-" + std::to_string(getpid()) + "-" + run;
  c.cyclone_config = dds::loopback_config();
  return c;
}

template <class T>
void publish(const dds::DdsConfig& config, double rate_hz, long samples) {
  const dds::Participant participant(config);
  const dds::Writer<T> writer(participant);
  const auto give_up = std::chrono::steady_clock::now() + 5s;
  while (writer.matched_readers() == 0 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(1ms);
  }
  std::this_thread::sleep_for(200ms);  // let the reader's side of discovery finish too
  const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / rate_hz));
  auto next = std::chrono::steady_clock::now();
  for (long k = 0; k < samples; ++k) {
    T sample{};
    writer.write(sample);
    next += period;
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(200ms);
}

template <class T>
void run(const char* stream, double rate_hz, double seconds) {
  const long samples = static_cast<long>(rate_hz * seconds);
  const dds::DdsConfig config =
      bench_config(std::string(stream) + "-" + std::to_string(static_cast<int>(rate_hz)));
  const pid_t child = fork();
  if (child == 0) {
    publish<T>(config, rate_hz, samples);
    _exit(0);
  }
  std::vector<double> latency_us;
  {
    const dds::Participant participant(config);
    const dds::Reader<T> reader(participant);
    // Until every sample is in, or 0.5 s passed without one after the first (keep-last-1:
    // a sample overwritten before it was taken is lost), or 8 s without any.
    auto give_up = std::chrono::steady_clock::now() + 8s;
    while (static_cast<long>(latency_us.size()) < samples &&
           std::chrono::steady_clock::now() < give_up) {
      if (!reader.wait(50ms)) continue;
      for (const auto& r : reader.take()) {
        if (!r.valid_data) continue;
        latency_us.push_back(static_cast<double>(r.reception_ns - r.source_ns) * 1e-3);
        give_up = std::chrono::steady_clock::now() + 500ms;
      }
    }
  }
  waitpid(child, nullptr, 0);
  if (latency_us.empty()) {
    std::printf("%-14s %6.0f Hz  no samples received\n", stream, rate_hz);
    return;
  }
  std::sort(latency_us.begin(), latency_us.end());
  const auto at = [&](double q) {
    return latency_us[static_cast<std::size_t>(q * static_cast<double>(latency_us.size() - 1))];
  };
  std::printf("%-14s %6.0f Hz  %5zu/%-5ld samples  p50 %7.1f us  p99 %7.1f us  max %7.1f us\n",
              stream, rate_hz, latency_us.size(), samples, at(0.50), at(0.99), latency_us.back());
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 1.0;
  if (!(seconds > 0 && seconds <= 60)) {
    std::fprintf(stderr, "usage: bench_dds [seconds per run, 0..60]\n");
    return 2;
  }
  std::printf("DDS publish-to-receive latency, two processes on loopback, %.1f s per run\n",
              seconds);
  try {
    run<AeroWorks_AircraftState>("AircraftState", 40, seconds);
    run<AeroWorks_AircraftState>("AircraftState", 1000, seconds);
    run<AeroWorks_ControlInput>("ControlInput", 40, seconds);
    run<AeroWorks_ControlInput>("ControlInput", 1000, seconds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dds: %s\n", e.what());
    return 1;
  }
  return 0;
}
