// The omgidl schemas of despin's DDS types: the whole idl/despin.idl (self-contained),
// embedded at build time, under the names "despin::<Type>"; and the channel of each topic,
// named as the topology names the DDS topic (deploy/topology/despin.topology).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "mcap/records.hpp"

namespace despin::mcap {

// The IDL types that the topology publishes on a topic, in topology order.
std::vector<std::string_view> despin_types();

std::string_view despin_idl_text();
// Schema{0, "despin::<type>", "omgidl", despin_idl_text()}; throws for an unknown type.
Schema despin_schema(std::string_view type);
// Channel{0, schema_id, "<the type's topic>", "cdr"}; throws for an unknown type.
Channel despin_channel(std::string_view type, std::uint16_t schema_id);
// The type of a despin topic ("despin_TwinState" -> "TwinState"), or throws.
std::string_view despin_type_of_topic(std::string_view topic);

}  // namespace despin::mcap
