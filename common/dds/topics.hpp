// Topic names and QoS profile names of despin, one place (docs/dds.md explains them).
//
// Topic names are plain "despin_<Type>" (no ROS 2 "rt/" prefix: despin is not a ROS graph; no
// "." either: Cyclone DDS 0.10, the ground segment, accepts only [A-Za-z0-9_/] in topic names).
// Profile names refer to <data_writer>/<data_reader> profiles of deploy/dds/*.xml; QoS
// lives in those files, never in code.
#pragma once

#include <string_view>

#include "despin.h"
#include "despinPubSubTypes.h"

namespace despin::dds {

namespace topic {
inline constexpr std::string_view kTwinState = "despin_TwinState";
inline constexpr std::string_view kPointingDisturbance = "despin_PointingDisturbance";
inline constexpr std::string_view kAimCommand = "despin_AimCommand";
inline constexpr std::string_view kPulseResult = "despin_PulseResult";
inline constexpr std::string_view kMeritMap = "despin_MeritMap";
inline constexpr std::string_view kRotationMeasurement = "despin_RotationMeasurement";
inline constexpr std::string_view kServiceStatus = "despin_ServiceStatus";
inline constexpr std::string_view kScenarioAnnouncement = "despin_ScenarioAnnouncement";
inline constexpr std::string_view kRunControl = "despin_RunControl";
}  // namespace topic

namespace profile {
inline constexpr std::string_view kParticipant = "despin_participant";
inline constexpr std::string_view kPulseCycle = "despin_pulse_cycle";  // reliable, volatile, keep-last 64
inline constexpr std::string_view kBulk = "despin_bulk";               // reliable, keep-last 2, async
inline constexpr std::string_view kLatched = "despin_latched";         // reliable, transient-local, keep-last 1
inline constexpr std::string_view kCommand = "despin_command";         // reliable, transient-local, keep-last 1
inline constexpr std::string_view kHealth = "despin_health";           // latched + 1 s deadline + 1 s liveliness
}  // namespace profile

// TopicTraits<T>: the default topic name, QoS profile and Fast DDS type support of T.
template <class T>
struct TopicTraits;

#define DESPIN_DDS_TOPIC_TRAITS(Type, topic_name, profile_name) \
  template <>                                                   \
  struct TopicTraits<::despin::Type> {                          \
    using PubSubType = ::despin::Type##PubSubType;              \
    static constexpr std::string_view topic = topic_name;       \
    static constexpr std::string_view profile = profile_name;   \
  };

DESPIN_DDS_TOPIC_TRAITS(TwinState, topic::kTwinState, profile::kPulseCycle)
DESPIN_DDS_TOPIC_TRAITS(PointingDisturbance, topic::kPointingDisturbance, profile::kPulseCycle)
DESPIN_DDS_TOPIC_TRAITS(AimCommand, topic::kAimCommand, profile::kPulseCycle)
DESPIN_DDS_TOPIC_TRAITS(PulseResult, topic::kPulseResult, profile::kPulseCycle)
DESPIN_DDS_TOPIC_TRAITS(RotationMeasurement, topic::kRotationMeasurement, profile::kPulseCycle)
DESPIN_DDS_TOPIC_TRAITS(MeritMap, topic::kMeritMap, profile::kBulk)
DESPIN_DDS_TOPIC_TRAITS(ScenarioAnnouncement, topic::kScenarioAnnouncement, profile::kLatched)
DESPIN_DDS_TOPIC_TRAITS(RunControl, topic::kRunControl, profile::kCommand)
DESPIN_DDS_TOPIC_TRAITS(ServiceStatus, topic::kServiceStatus, profile::kHealth)

#undef DESPIN_DDS_TOPIC_TRAITS

}  // namespace despin::dds
