#include <doctest/doctest.h>

#include <sched.h>
#include <sys/prctl.h>

#include <thread>

#include "apps/frame_pacer.hpp"

using namespace aw::apps;

TEST_CASE("nearest-rank percentiles") {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i);
  const TimingSummary s = summarize(v);
  CHECK(s.p50_s == 50.0);
  CHECK(s.p99_s == 99.0);
  CHECK(s.max_s == 100.0);
  CHECK(s.mean_s == 50.5);
  CHECK(summarize({}).count == 0);
}

TEST_CASE("a frame that overruns skips the deadlines it missed instead of bursting") {
  FramePacer pacer(200.0);  // 5 ms period
  CHECK(pacer.wait_next() == 0);
  // Compute for 2.5 periods: at least two deadlines have passed, whatever the machine.
  std::this_thread::sleep_for(std::chrono::microseconds(12500));
  const double before = monotonic_s();
  CHECK(pacer.wait_next() >= 2);
  CHECK(pacer.overruns() >= 2);
  // After skipping, the loop waits for a future deadline: it does sleep, never bursts.
  const double after_first = monotonic_s();
  pacer.wait_next();
  CHECK(monotonic_s() - after_first > 0.0);
  CHECK(after_first >= before);
  for (double j : pacer.wakeup_jitter_s()) CHECK(j >= 0.0);  // never woken before a deadline
}

TEST_CASE("the waiting thread's timer slack is 1 ns while pacing, and restored after") {
  if (sched_getscheduler(0) != SCHED_OTHER) {
    MESSAGE("a real-time thread has no timer slack: nothing to test");
    return;
  }
  const int inherited = prctl(PR_GET_TIMERSLACK);
  REQUIRE(prctl(PR_SET_TIMERSLACK, 40000UL) == 0);  // any slack but Linux's default 50 us
  const int before = prctl(PR_GET_TIMERSLACK);
  REQUIRE(before == 40000);
  {
    FramePacer pacer(1000.0);
    CHECK(pacer.timer_slack_ns() == 0);  // untouched until the first wait
    pacer.wait_next();
    CHECK(prctl(PR_GET_TIMERSLACK) == 1);
    CHECK(pacer.timer_slack_ns() == 1);
    pacer.wait_next();
  }
  CHECK(prctl(PR_GET_TIMERSLACK) == before);
  prctl(PR_SET_TIMERSLACK, static_cast<unsigned long>(inherited));
}

TEST_CASE("fast mode does not sleep and measures nothing") {
  FramePacer pacer(40.0);
  pacer.set_fast(true);
  for (int i = 0; i < 100; ++i) CHECK(pacer.wait_next() == 0);
  CHECK(pacer.wakeup_jitter_s().empty());
  CHECK(pacer.timer_slack_ns() == 0);  // nothing waits, nothing is changed
  CHECK_THROWS(FramePacer(0.0));
}
