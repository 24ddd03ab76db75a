// Real-time pacing of the simulation loop.
//
// The loop sleeps to absolute deadlines on CLOCK_MONOTONIC (clock_nanosleep with
// TIMER_ABSTIME), so the period does not drift with the compute time of each frame. A
// frame that finishes after its successor's deadline is an overrun: the missed periods are
// skipped (the next deadline is the first one still in the future) and counted, rather than
// run back to back to "catch up", which would replay stale inputs to the platform.
// Wake-up jitter is the lateness of each wake-up against its deadline.
//
// Linux lets the kernel wake a SCHED_OTHER thread up to its timer slack after the time it
// asked for (50 us by default), so that it can batch wake-ups. The pacer sets the slack of
// the thread that waits to 1 ns while it paces, and puts the old one back when it is
// destroyed; slack is a thread's own, so the pacer is to be destroyed on the thread that
// waits. (SCHED_FIFO threads have none.)
#pragma once

#include <cstdint>
#include <ctime>
#include <vector>

namespace aw::apps {

// Monotonic time in seconds.
double monotonic_s();
// CPU time this process has used so far, all its threads, user and system, in seconds
// (CLOCK_PROCESS_CPUTIME_ID).
double process_cpu_s();

// Summary of a series of durations (seconds): percentiles by nearest rank.
struct TimingSummary {
  double p50_s = 0.0;
  double p99_s = 0.0;
  double max_s = 0.0;
  double mean_s = 0.0;
  std::size_t count = 0;
};
TimingSummary summarize(std::vector<double> samples_s);

class FramePacer {
 public:
  explicit FramePacer(double rate_hz);
  ~FramePacer();
  FramePacer(const FramePacer&) = delete;
  FramePacer& operator=(const FramePacer&) = delete;

  // Sleeps until the next frame's deadline (returns at once in fast mode) and returns the
  // number of periods skipped since the previous call (0 when on time).
  std::uint64_t wait_next();
  // Fast mode: no sleeping, for batch runs; jitter and overruns are not measured.
  void set_fast(bool fast) { fast_ = fast; }

  double period_s() const { return static_cast<double>(period_ns_) * 1e-9; }
  std::uint64_t overruns() const { return overruns_; }
  const std::vector<double>& wakeup_jitter_s() const { return jitter_s_; }
  // The waiting thread's timer slack while pacing, ns (0 before the first wait or in fast
  // mode; the system's value if it could not be set).
  long timer_slack_ns() const { return slack_ns_; }

 private:
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;  // absolute deadline of the next frame
  bool started_ = false;
  bool fast_ = false;
  std::uint64_t overruns_ = 0;
  long slack_ns_ = 0;
  long saved_slack_ns_ = -1;  // the thread's slack before the first wait; -1: untouched
  std::vector<double> jitter_s_;
};

}  // namespace aw::apps
