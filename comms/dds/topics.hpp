// The six AeroWorks topics (comms/idl/aeroworks_topics.idl): for each IDL type, its topic
// name, its idlc-generated descriptor and its QoS profile (comms/dds/qos.hpp).
#pragma once

#include <type_traits>

#include "aeroworks_topics.h"
#include "comms/dds/qos.hpp"

namespace aw::comms::dds {

template <class T>
struct TopicTraits;

#define AW_DDS_TOPIC(Type, Kind)                                                           \
  template <>                                                                              \
  struct TopicTraits<AeroWorks_##Type> {                                                   \
    static constexpr const char* name = "AeroWorks_" #Type;                                \
    static constexpr StreamKind kind = StreamKind::Kind;                                   \
    static const dds_topic_descriptor_t* descriptor() { return &AeroWorks_##Type##_desc; } \
  }

AW_DDS_TOPIC(AircraftState, state);
AW_DDS_TOPIC(MotionCue, state);
AW_DDS_TOPIC(PlatformState, state);
AW_DDS_TOPIC(SimStatus, status);
AW_DDS_TOPIC(ControlInput, input);
AW_DDS_TOPIC(MotionInput, input);

#undef AW_DDS_TOPIC

// Every topic type is a fixed-size C struct (arrays and bounded strings only), so samples
// are copied into caller memory and never need a loan returned.
template <class T>
concept Topic = std::is_trivially_copyable_v<T> && requires {
  TopicTraits<T>::name;
};

}  // namespace aw::comms::dds
