// Real-time scheduling for the frame loop: the SCHED_FIFO policy at a given priority, so
// that ordinary processes never delay a frame's wake-up, and mlockall(MCL_CURRENT |
// MCL_FUTURE), so that no page fault stalls one. Both need CAP_SYS_NICE / CAP_IPC_LOCK (or
// root, or an rtprio/memlock limit in /etc/security/limits.conf); without them the run
// goes on at normal priority and says why.
#pragma once

#include <string>

namespace aw::apps {

struct RealtimeScheduling {
  bool fifo = false;    // SCHED_FIFO is in force
  bool locked = false;  // memory is locked
  int priority = 0;
  std::string problem;  // empty when both took effect; else what failed and why
};

// Priority 1..99 (sched_get_priority_min/max of SCHED_FIFO); out of range is clamped.
RealtimeScheduling enable_realtime(int priority);

// Back to SCHED_OTHER with memory unlocked, for the work after the frame loop (the summary,
// gnuplot as a child process), which must not hold a real-time priority.
void leave_realtime(const RealtimeScheduling& r);

}  // namespace aw::apps
