#include "mcap/despin_schemas.hpp"

#include <stdexcept>

#include "despin_idl_text.hpp"   // generated: kDespinIdlText

namespace despin::mcap {

std::string_view despin_idl_text() { return kDespinIdlText; }

Schema despin_schema(std::string_view type) {
  for (const auto& t : kDespinTypes)
    if (t.type == type) return Schema{0, "despin::" + std::string(type), "omgidl", std::string(kDespinIdlText)};
  throw std::invalid_argument("despin type \"" + std::string(type) + "\" is not in idl/despin.idl");
}

Channel despin_channel(std::string_view type, std::uint16_t schema_id) {
  for (const auto& t : kDespinTypes)
    if (t.type == type) return Channel{0, schema_id, std::string(t.topic), "cdr", {}};
  throw std::invalid_argument("despin type \"" + std::string(type) + "\" is not in idl/despin.idl");
}

std::string_view despin_type_of_topic(std::string_view topic) {
  for (const auto& t : kDespinTypes)
    if (t.topic == topic) return t.type;
  throw std::invalid_argument("topic \"" + std::string(topic) + "\" is not a despin topic (despin_<Type>)");
}

}  // namespace despin::mcap
