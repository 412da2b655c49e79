#include "mcap/despin_schemas.hpp"

#include <stdexcept>

#include "despin_idl_text.hpp"   // generated: kDespinIdlText
#include "topology/topology.hpp"

namespace despin::mcap {

std::vector<std::string_view> despin_types() {
  std::vector<std::string_view> out;
  for (const auto& t : topology::despin_topology().topic()) out.push_back(t.type());
  return out;
}

std::string_view despin_idl_text() { return kDespinIdlText; }

Schema despin_schema(std::string_view type) {
  topology::topic(type);  // throws for a type that is not a topic
  return Schema{0, "despin::" + std::string(type), "omgidl", std::string(kDespinIdlText)};
}

Channel despin_channel(std::string_view type, std::uint16_t schema_id) {
  return Channel{0, schema_id, topology::topic(type).name(), "cdr", {}};
}

std::string_view despin_type_of_topic(std::string_view topic) {
  if (const auto* t = topology::find_topic_by_name(topic)) return t->type();
  throw std::invalid_argument("topic \"" + std::string(topic) + "\" is not a despin topic (deploy/topology/despin.topology)");
}

}  // namespace despin::mcap
