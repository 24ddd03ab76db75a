#include "comms/dds/qos.hpp"

#include <stdexcept>
#include <utility>

namespace aw::comms::dds {

Qos::Qos() : qos_(dds_create_qos()) {
  if (qos_ == nullptr) throw std::bad_alloc();
}
Qos::Qos(Qos&& other) noexcept : qos_(std::exchange(other.qos_, nullptr)) {}
Qos& Qos::operator=(Qos&& other) noexcept {
  if (this != &other) {
    if (qos_ != nullptr) dds_delete_qos(qos_);
    qos_ = std::exchange(other.qos_, nullptr);
  }
  return *this;
}
Qos::~Qos() {
  if (qos_ != nullptr) dds_delete_qos(qos_);
}

dds_duration_t to_dds(std::chrono::nanoseconds d) {
  return static_cast<dds_duration_t>(d.count());
}

Qos stream_qos(StreamKind kind, std::int32_t ownership_strength) {
  Qos q;
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 1);
  switch (kind) {
    case StreamKind::state:
      dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
      dds_qset_liveliness(q.get(), DDS_LIVELINESS_AUTOMATIC, to_dds(state_lease));
      break;
    case StreamKind::input:
      // A writer blocks at most 10 ms on a full history before write() reports a timeout.
      dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(10));
      dds_qset_durability(q.get(), DDS_DURABILITY_VOLATILE);
      dds_qset_deadline(q.get(), to_dds(input_deadline));
      dds_qset_liveliness(q.get(), DDS_LIVELINESS_AUTOMATIC, to_dds(input_lease));
      dds_qset_ownership(q.get(), DDS_OWNERSHIP_EXCLUSIVE);
      dds_qset_ownership_strength(q.get(), ownership_strength);
      break;
    case StreamKind::status:
      dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(10));
      dds_qset_durability(q.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_liveliness(q.get(), DDS_LIVELINESS_AUTOMATIC, to_dds(status_lease));
      break;
  }
  return q;
}

}  // namespace aw::comms::dds
