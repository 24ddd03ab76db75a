// A reader of an input topic (ControlInput or MotionInput) that passes on only samples
// that pass check_input() (comms/dds/input_validation.hpp), counts the others, and says
// whether a live writer is still there (the input lease, comms/dds/qos.hpp, is 300 ms).
#pragma once

#include <optional>

#include "comms/dds/endpoint.hpp"
#include "comms/dds/input_validation.hpp"

namespace aw::comms::dds {

template <Topic T>
class InputReader {
 public:
  explicit InputReader(const Participant& p, InputLimits limits = {})
      : reader_(p), limits_(limits) {}

  // The newest acceptable sample received since the last call, if any.
  std::optional<T> poll() {
    std::optional<T> latest;
    for (const Received<T>& r : reader_.take()) {
      if (!r.valid_data) continue;
      if (const auto fault = check_input(r.value, r.reception_ns, limits_)) {
        ++counters_.rejected[static_cast<std::size_t>(*fault)];
        continue;
      }
      ++counters_.accepted;
      latest = r.value;
    }
    return latest;
  }

  bool writer_alive() const { return reader_.liveliness().alive_writers > 0; }
  const InputCounters& counters() const { return counters_; }
  const Reader<T>& reader() const { return reader_; }

 private:
  Reader<T> reader_;
  InputLimits limits_;
  InputCounters counters_;
};

}  // namespace aw::comms::dds
