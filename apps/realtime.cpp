#include "apps/realtime.hpp"

#include <sched.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace aw::apps {

RealtimeScheduling enable_realtime(int priority) {
  RealtimeScheduling r;
  const int lo = sched_get_priority_min(SCHED_FIFO), hi = sched_get_priority_max(SCHED_FIFO);
  r.priority = std::clamp(priority, lo, hi);
  sched_param param{};
  param.sched_priority = r.priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) == 0) {
    r.fifo = true;
  } else {
    r.problem = std::string("sched_setscheduler(SCHED_FIFO): ") + std::strerror(errno);
  }
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer maps terabytes of shadow memory: locking it all cannot succeed.
  r.problem += (r.problem.empty() ? "" : "; ") + std::string("mlockall: not in sanitizer builds");
  return r;
#endif
  if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    r.locked = true;
  } else {
    r.problem += (r.problem.empty() ? "" : "; ") + std::string("mlockall: ") + std::strerror(errno);
  }
  return r;
}

void leave_realtime(const RealtimeScheduling& r) {
  if (r.fifo) {
    const sched_param normal{};
    sched_setscheduler(0, SCHED_OTHER, &normal);
  }
  if (r.locked) munlockall();
}

}  // namespace aw::apps
