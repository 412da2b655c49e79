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
  std::string_view topic;   // "despin.TwinState" (dds/topics.hpp)
};

// Every struct of idl/despin.idl that is published on a topic.
inline constexpr std::array<DespinType, 9> kDespinTypes = {{
    {"TwinState", "despin.TwinState"},
    {"PointingDisturbance", "despin.PointingDisturbance"},
    {"AimCommand", "despin.AimCommand"},
    {"PulseResult", "despin.PulseResult"},
    {"MeritMap", "despin.MeritMap"},
    {"RotationMeasurement", "despin.RotationMeasurement"},
    {"ServiceStatus", "despin.ServiceStatus"},
    {"ScenarioAnnouncement", "despin.ScenarioAnnouncement"},
    {"RunControl", "despin.RunControl"},
}};

std::string_view despin_idl_text();
// Schema{0, "despin::<type>", "omgidl", despin_idl_text()}; throws for an unknown type.
Schema despin_schema(std::string_view type);
// Channel{0, schema_id, "despin.<type>", "cdr"}.
Channel despin_channel(std::string_view type, std::uint16_t schema_id);
// The type of a despin topic ("despin.TwinState" -> "TwinState"), or throws.
std::string_view despin_type_of_topic(std::string_view topic);

}  // namespace despin::mcap
