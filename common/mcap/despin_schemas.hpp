// The omgidl schemas of despin's DDS types: the whole idl/despin.idl (self-contained),
// embedded at build time, under the names "despin::<Type>"; and the topic of each type.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "mcap/records.hpp"

namespace despin::mcap {

struct DespinType {
  std::string_view type;    // "TwinState"
  std::string_view topic;   // "despin_TwinState": the DDS topic and the MCAP channel topic
};

// DDS topic names are "despin_<Type>": Cyclone DDS 0.10 accepts only [A-Za-z0-9_/] in
// topic names (dds_create_topic returns BAD_PARAMETER for "despin.TwinState"), so the
// onboard Fast DDS topics must use the same "despin_<Type>" names to meet the ground.

// Every struct of idl/despin.idl that is published on a topic.
inline constexpr std::array<DespinType, 9> kDespinTypes = {{
    {"TwinState", "despin_TwinState"},
    {"PointingDisturbance", "despin_PointingDisturbance"},
    {"AimCommand", "despin_AimCommand"},
    {"PulseResult", "despin_PulseResult"},
    {"MeritMap", "despin_MeritMap"},
    {"RotationMeasurement", "despin_RotationMeasurement"},
    {"ServiceStatus", "despin_ServiceStatus"},
    {"ScenarioAnnouncement", "despin_ScenarioAnnouncement"},
    {"RunControl", "despin_RunControl"},
}};

std::string_view despin_idl_text();
// Schema{0, "despin::<type>", "omgidl", despin_idl_text()}; throws for an unknown type.
Schema despin_schema(std::string_view type);
// Channel{0, schema_id, "despin_<type>", "cdr"}.
Channel despin_channel(std::string_view type, std::uint16_t schema_id);
// The type of a despin topic ("despin_TwinState" -> "TwinState"), or throws.
std::string_view despin_type_of_topic(std::string_view topic);

}  // namespace despin::mcap
