// The newest acceptable sample of one DDS input topic (ControlInput or MotionInput) and
// whether its source is live: its writer alive (300 ms liveliness lease, comms/dds/qos.hpp)
// and an accepted sample (comms/dds/input_validation.hpp) no older than stale_s. A writer
// that only sends rejected samples is therefore not live either. Times: monotonic seconds.
#pragma once

#include <optional>

#include "comms/dds/input_reader.hpp"

namespace aw::apps {

template <comms::dds::Topic T>
class DdsInput {
 public:
  DdsInput(const comms::dds::Participant& participant, double stale_s)
      : reader_(participant), stale_s_(stale_s) {}

  // Takes what arrived since the last call; returns live().
  bool update(double now_s) {
    fresh_ = false;
    if (const std::optional<T> sample = reader_.poll()) {
      last_ = *sample;
      last_s_ = now_s;
      fresh_ = true;
    }
    live_ = last_.has_value() && now_s - last_s_ < stale_s_ && reader_.writer_alive();
    return live_;
  }

  bool live() const { return live_; }
  bool fresh() const { return fresh_; }  // a new sample arrived in the last update()
  const std::optional<T>& last() const { return last_; }
  const comms::dds::InputCounters& counters() const { return reader_.counters(); }

 private:
  comms::dds::InputReader<T> reader_;
  double stale_s_;
  std::optional<T> last_;
  double last_s_ = 0.0;
  bool fresh_ = false;
  bool live_ = false;
};

}  // namespace aw::apps
