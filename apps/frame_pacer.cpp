#include "apps/frame_pacer.hpp"

#include <sys/prctl.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace aw::apps {
namespace {

std::int64_t now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

timespec to_timespec(std::int64_t ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  return ts;
}

}  // namespace

double monotonic_s() {
  return static_cast<double>(now_ns()) * 1e-9;
}

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

TimingSummary summarize(std::vector<double> samples_s) {
  TimingSummary s;
  s.count = samples_s.size();
  if (samples_s.empty()) return s;
  std::sort(samples_s.begin(), samples_s.end());
  const auto rank = [&](double q) {
    const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(s.count)));
    return samples_s[std::clamp<std::size_t>(i, 1, s.count) - 1];
  };
  s.p50_s = rank(0.50);
  s.p99_s = rank(0.99);
  s.max_s = samples_s.back();
  s.mean_s =
      std::accumulate(samples_s.begin(), samples_s.end(), 0.0) / static_cast<double>(s.count);
  return s;
}

FramePacer::FramePacer(double rate_hz) {
  if (!(rate_hz >= 1.0 && rate_hz <= 10000.0)) {
    throw std::invalid_argument("frame rate must lie in [1, 10000] Hz");
  }
  period_ns_ = std::llround(1e9 / rate_hz);
}

FramePacer::~FramePacer() {
  if (saved_slack_ns_ > 0) prctl(PR_SET_TIMERSLACK, static_cast<unsigned long>(saved_slack_ns_));
}

std::uint64_t FramePacer::wait_next() {
  if (fast_) return 0;
  if (!started_) {
    started_ = true;
    const int old_slack = prctl(PR_GET_TIMERSLACK);
    if (old_slack > 0 && prctl(PR_SET_TIMERSLACK, 1UL) == 0) saved_slack_ns_ = old_slack;
    const int slack = prctl(PR_GET_TIMERSLACK);
    slack_ns_ = slack >= 0 ? slack : 0;
    next_ns_ = now_ns() + period_ns_;
  }
  std::uint64_t skipped = 0;
  std::int64_t now = now_ns();
  if (now > next_ns_) {
    // Late already: skip the periods that have passed; wait for the next one still ahead.
    skipped = static_cast<std::uint64_t>((now - next_ns_) / period_ns_) + 1;
    next_ns_ += static_cast<std::int64_t>(skipped) * period_ns_;
    overruns_ += skipped;
  }
  const timespec deadline = to_timespec(next_ns_);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
  now = now_ns();
  jitter_s_.push_back(static_cast<double>(now - next_ns_) * 1e-9);
  next_ns_ += period_ns_;
  return skipped;
}

}  // namespace aw::apps
