// Cyclone DDS's own log: the warnings and errors of the DDS stack (a sample that could not
// be deserialized, a configuration problem), which it writes to stderr from its own
// threads. A peer sending malformed samples makes one line per sample: 340,000 lines in
// 7 s, and a stderr nobody reads then blocks Cyclone's receive thread, and with it every
// valid sample. capture_cyclone_log() takes the log over for the process: every message is
// counted, the first few are written to stderr when it can take them without blocking,
// and the rest are left for the counts, which the simulator reports.
#pragma once

#include <cstdint>
#include <string>

namespace aw::comms::dds {

struct CycloneLogCounts {
  std::uint64_t messages = 0;           // every warning, error or fatal message
  std::uint64_t malformed_samples = 0;  // of which: "deserialization ... failed"
  std::uint64_t shown = 0;              // of which: written to stderr
  std::string first_malformed;          // the first such message, as Cyclone wrote it
};

// Messages written to stderr before the rest are only counted.
inline constexpr std::uint64_t cyclone_messages_shown = 10;

// Installs the sink (once per process; later calls do nothing).
void capture_cyclone_log();

CycloneLogCounts cyclone_log_counts();

}  // namespace aw::comms::dds
