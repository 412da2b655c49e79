#include "recorded_derived.hpp"

#include <string>

#include "foxglove/scene_mesh.hpp"

namespace despin::ground {

RecordedDerived::RecordedDerived(mcap::MessageSink& sink)
    : sink_(sink), derived_(foxglove::scene_mesh_from_scenario_text) {
  std::string last_name;
  std::uint16_t schema = 0;
  for (const auto& c : foxglove::derived_channels()) {
    if (c.schema_name != last_name)  // the two SceneUpdate channels share one schema record
      schema = sink_.add_schema(mcap::Schema{0, std::string(c.schema_name), std::string(foxglove::kDerivedSchemaEncoding),
                                             std::string(c.schema)});
    last_name = std::string(c.schema_name);
    channel_.push_back(sink_.add_channel(mcap::Channel{0, schema, std::string(c.topic), std::string(foxglove::kDerivedEncoding), {}}));
    sequence_.push_back(0);
  }
}

void RecordedDerived::on_written(std::string_view topic, std::span<const std::uint8_t> cdr, std::uint64_t log_ns,
                                 std::uint64_t publish_ns) {
  for (const auto& m : derived_.on_sample(topic, cdr, log_ns)) {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(m.json.data());
    sink_.write(mcap::MessageRef{channel_[m.channel], sequence_[m.channel]++, log_ns, publish_ns,
                                 std::span<const std::uint8_t>(bytes, m.json.size())});
    ++written_;
  }
}

}  // namespace despin::ground
