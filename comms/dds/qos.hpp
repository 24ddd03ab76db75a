// The three QoS profiles of AeroWorks's topics, chosen by what each stream is for:
//
//   state  (AircraftState, MotionCue, PlatformState): best effort, keep last 1, volatile,
//          automatic liveliness with a 500 ms lease. A late frame is worth nothing; the
//          next one replaces it.
//   input  (ControlInput, MotionInput): reliable, keep last 1, volatile, deadline 100 ms,
//          automatic liveliness with a 300 ms lease, exclusive ownership: of several
//          writers, only the live one with the highest strength is heard.
//   status (SimStatus): reliable, transient-local, keep last 1, automatic liveliness
//          500 ms: a late joiner receives the current status at once.
//
// Readers and writers use the same profile, so every request/offer pair is compatible.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>

namespace aw::comms::dds {

enum class StreamKind { state, input, status };

inline constexpr std::chrono::milliseconds state_lease{500};
inline constexpr std::chrono::milliseconds input_lease{300};
inline constexpr std::chrono::milliseconds input_deadline{100};
inline constexpr std::chrono::milliseconds status_lease{500};

// A dds_qos_t owned; move-only.
class Qos {
 public:
  Qos();
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  Qos(Qos&& other) noexcept;
  Qos& operator=(Qos&& other) noexcept;
  ~Qos();
  dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

// The reader / writer QoS of a stream kind. ownership_strength only matters for a writer
// of an input stream.
Qos stream_qos(StreamKind kind, std::int32_t ownership_strength = 0);

dds_duration_t to_dds(std::chrono::nanoseconds d);

}  // namespace aw::comms::dds
