// The type bindings of despin's topics for Fast DDS: TopicTraits<T> names the IDL type and its
// type support; the topic name and QoS profile of each type come from the topology
// (deploy/topology/despin.topology, docs/dds.md). Profile names refer to
// <data_writer>/<data_reader> profiles of deploy/dds/*.xml; QoS lives in those files, never in code.
#pragma once

#include <string_view>

#include "despin.h"
#include "despinPubSubTypes.h"
#include "topology/topology.hpp"

namespace despin::dds {

namespace profile {
inline constexpr std::string_view kParticipant = "despin_participant";  // the <participant> profile
}  // namespace profile

// TopicTraits<T>: the IDL type name and Fast DDS type support of T. Its topic name and QoS
// profile come from the topology (topic_name<T>(), profile_name<T>()).
template <class T>
struct TopicTraits;

#define DESPIN_DDS_TOPIC_TRAITS(Type)                \
  template <>                                        \
  struct TopicTraits<::despin::Type> {               \
    using PubSubType = ::despin::Type##PubSubType;   \
    static constexpr std::string_view type = #Type;  \
  };

DESPIN_DDS_TOPIC_TRAITS(TwinState)
DESPIN_DDS_TOPIC_TRAITS(PointingDisturbance)
DESPIN_DDS_TOPIC_TRAITS(AimCommand)
DESPIN_DDS_TOPIC_TRAITS(PulseResult)
DESPIN_DDS_TOPIC_TRAITS(RotationMeasurement)
DESPIN_DDS_TOPIC_TRAITS(MeritMap)
DESPIN_DDS_TOPIC_TRAITS(ScenarioAnnouncement)
DESPIN_DDS_TOPIC_TRAITS(RunControl)
DESPIN_DDS_TOPIC_TRAITS(ServiceStatus)
DESPIN_DDS_TOPIC_TRAITS(PlantTruth)
DESPIN_DDS_TOPIC_TRAITS(OperatorAction)
DESPIN_DDS_TOPIC_TRAITS(MissionForecast)
DESPIN_DDS_TOPIC_TRAITS(Alarm)

#undef DESPIN_DDS_TOPIC_TRAITS

// The topology's topic name and QoS profile of T ("despin_TwinState", "despin_pulse_cycle").
template <class T>
std::string_view topic_name() { return topology::topic(TopicTraits<T>::type).name(); }
template <class T>
std::string_view profile_name() { return topology::topic(TopicTraits<T>::type).profile(); }

}  // namespace despin::dds
