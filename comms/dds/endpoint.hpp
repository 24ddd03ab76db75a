// Typed writer and reader of one AeroWorks topic over the Cyclone C API. Each owns its
// topic handle and endpoint (children of the participant: they go with it).
//
// Reader::liveliness() surfaces whether the topic's writers are alive: a writer that stops
// asserting liveliness (a crashed or killed process) is counted not alive once its lease
// (comms/dds/qos.hpp) expires, and its instance becomes NOT_ALIVE_NO_WRITERS.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <vector>

#include "comms/dds/check.hpp"
#include "comms/dds/entity.hpp"
#include "comms/dds/participant.hpp"
#include "comms/dds/topics.hpp"

namespace aw::comms::dds {

template <Topic T>
Entity make_topic(const Participant& p) {
  return Entity(check(dds_create_topic(p.get(), TopicTraits<T>::descriptor(), TopicTraits<T>::name,
                                       nullptr, nullptr),
                      "dds_create_topic"));
}

template <Topic T>
class Writer {
 public:
  // ownership_strength decides, for input topics, which of several live writers is heard.
  explicit Writer(const Participant& p, std::int32_t ownership_strength = 0)
      : topic_(make_topic<T>(p)) {
    const Qos qos = stream_qos(TopicTraits<T>::kind, ownership_strength);
    writer_ = Entity(check(dds_create_writer(p.publisher(), topic_.get(), qos.get(), nullptr),
                           "dds_create_writer"));
  }
  void write(const T& sample) const { check(dds_write(writer_.get(), &sample), "dds_write"); }
  // Readers currently matched with this writer.
  std::int32_t matched_readers() const {
    dds_publication_matched_status_t s{};
    check(dds_get_publication_matched_status(writer_.get(), &s),
          "dds_get_publication_matched_status");
    return static_cast<std::int32_t>(s.current_count);
  }
  dds_entity_t get() const { return writer_.get(); }

 private:
  Entity topic_;
  Entity writer_;
};

template <class T>
struct Received {
  T value{};
  bool valid_data = false;        // false: a state change (e.g. no writers left), no value
  std::int64_t source_ns = 0;     // the writer's source timestamp, wall clock
  std::int64_t reception_ns = 0;  // when this process received it, wall clock
  bool instance_alive = true;     // false once every writer of the instance is gone
};

struct Liveliness {
  std::int32_t alive_writers = 0;
  std::int32_t not_alive_writers = 0;  // writers whose lease expired and not yet gone
};

template <Topic T>
class Reader {
 public:
  // history_depth: samples kept until taken (keep last). The topic's own QoS keeps the
  // last one, what a reader of the latest state wants; a reader that must see every
  // sample between its takes (a recorder) asks for more.
  explicit Reader(const Participant& p, std::int32_t history_depth = 1) : topic_(make_topic<T>(p)) {
    const Qos qos = stream_qos(TopicTraits<T>::kind);
    if (history_depth > 1) dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, history_depth);
    reader_ = Entity(check(dds_create_reader(p.subscriber(), topic_.get(), qos.get(), nullptr),
                           "dds_create_reader"));
    waitset_ = Entity(check(dds_create_waitset(p.get()), "dds_create_waitset"));
    condition_ = Entity(
        check(dds_create_readcondition(reader_.get(), DDS_ANY_STATE), "dds_create_readcondition"));
    check(dds_waitset_attach(waitset_.get(), condition_.get(), 0), "dds_waitset_attach");
  }

  // Blocks until a sample (or a state change) is available, or the timeout passes.
  bool wait(std::chrono::nanoseconds timeout) const {
    return check(dds_waitset_wait(waitset_.get(), nullptr, 0, to_dds(timeout)),
                 "dds_waitset_wait") > 0;
  }

  // Takes everything received so far, oldest first.
  std::vector<Received<T>> take() const {
    constexpr std::size_t batch = 16;
    std::vector<Received<T>> out;
    for (;;) {
      std::array<T, batch> samples{};
      std::array<void*, batch> pointers{};
      std::array<dds_sample_info_t, batch> infos{};
      for (std::size_t i = 0; i < batch; ++i) pointers[i] = &samples[i];
      const dds_return_t n =
          check(dds_take(reader_.get(), pointers.data(), infos.data(), batch, batch), "dds_take");
      const std::int64_t now = dds_time();
      for (dds_return_t i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        out.push_back({samples[k], infos[k].valid_data, infos[k].source_timestamp, now,
                       infos[k].instance_state == DDS_IST_ALIVE});
      }
      if (static_cast<std::size_t>(n) < batch) return out;
    }
  }

  Liveliness liveliness() const {
    dds_liveliness_changed_status_t s{};
    check(dds_get_liveliness_changed_status(reader_.get(), &s),
          "dds_get_liveliness_changed_status");
    return {static_cast<std::int32_t>(s.alive_count), static_cast<std::int32_t>(s.not_alive_count)};
  }
  // Writers currently matched with this reader.
  std::int32_t matched_writers() const {
    dds_subscription_matched_status_t s{};
    check(dds_get_subscription_matched_status(reader_.get(), &s),
          "dds_get_subscription_matched_status");
    return static_cast<std::int32_t>(s.current_count);
  }
  // Deadline periods (input topics) in which no sample arrived, since the reader started.
  std::uint32_t deadlines_missed() const {
    dds_requested_deadline_missed_status_t s{};
    check(dds_get_requested_deadline_missed_status(reader_.get(), &s),
          "dds_get_requested_deadline_missed_status");
    return s.total_count;
  }
  dds_entity_t get() const { return reader_.get(); }

 private:
  Entity topic_;
  Entity reader_;
  Entity waitset_;
  Entity condition_;
};

}  // namespace aw::comms::dds
