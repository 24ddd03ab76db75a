#include "comms/dds/cyclone_log.hpp"

#include <dds/dds.h>
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <mutex>
#include <string_view>

namespace aw::comms::dds {
namespace {

struct Log {
  std::atomic<std::uint64_t> messages{0};
  std::atomic<std::uint64_t> malformed{0};
  std::atomic<std::uint64_t> shown{0};
  std::mutex mutex;  // for first_malformed and for the writes
  std::string first_malformed;
};

Log& log() {
  static Log instance;
  return instance;
}

// stderr can take a line now (a terminal, a file, or a pipe with room).
bool stderr_ready() {
  pollfd p{STDERR_FILENO, POLLOUT, 0};
  return ::poll(&p, 1, 0) == 1 && (p.revents & POLLOUT) != 0;
}

void sink(void* /*user*/, const dds_log_data_t* data) {
  Log& l = log();
  const std::uint64_t n = ++l.messages;
  const std::string_view text(data->message, data->size);
  const bool malformed = text.find("deserialization") != std::string_view::npos;
  if (malformed && ++l.malformed == 1) {
    const std::lock_guard lock(l.mutex);
    l.first_malformed.assign(text.substr(0, 300));
    while (!l.first_malformed.empty() && l.first_malformed.back() == '\n') {
      l.first_malformed.pop_back();
    }
  }
  if (n > cyclone_messages_shown) return;
  const std::lock_guard lock(l.mutex);
  if (!stderr_ready()) return;
  const std::string line = "cyclonedds: " + std::string(text.substr(data->hdrsize));
  const bool newline = !line.empty() && line.back() == '\n';
  if (::write(STDERR_FILENO, line.data(), line.size()) > 0) ++l.shown;
  if (!newline) (void)::write(STDERR_FILENO, "\n", 1);
}

}  // namespace

void capture_cyclone_log() {
  static std::once_flag once;
  std::call_once(once, [] { dds_set_log_sink(&sink, nullptr); });
}

CycloneLogCounts cyclone_log_counts() {
  Log& l = log();
  CycloneLogCounts c;
  c.messages = l.messages.load();
  c.malformed_samples = l.malformed.load();
  c.shown = l.shown.load();
  const std::lock_guard lock(l.mutex);
  c.first_malformed = l.first_malformed;
  return c;
}

}  // namespace aw::comms::dds
