#include "derived_feed.hpp"

#include "foxglove/scene_mesh.hpp"

namespace despin::console {

DerivedFeed::DerivedFeed(std::uint32_t first_id, WsServer& server, bool derive)
    : first_id_(first_id), server_(server), derive_(derive), derived_(foxglove::scene_mesh_from_scenario_text) {
  std::uint32_t id = first_id;
  for (const auto& c : foxglove::derived_channels()) {
    if (c.latched) server_.history().set_latched(id);
    channels_.push_back(ChannelInfo{id++, std::string(c.topic), std::string(foxglove::kDerivedEncoding),
                                    std::string(c.schema_name), std::string(c.schema),
                                    std::string(foxglove::kDerivedSchemaEncoding)});
  }
}

void DerivedFeed::on_raw(std::string_view topic, const std::vector<std::uint8_t>& cdr, std::uint64_t log_ns,
                         std::vector<OutgoingSample>& out) {
  if (!derive_) return;
  std::vector<foxglove::DerivedMessage> derived;
  {
    std::lock_guard lock(mu_);
    derived = derived_.on_sample(topic, cdr, log_ns);
  }
  for (const auto& m : derived) {
    ++published_;
    out.push_back({first_id_ + static_cast<std::uint32_t>(m.channel), log_ns,
                   std::make_shared<const std::vector<std::uint8_t>>(m.json.begin(), m.json.end())});
  }
}

bool DerivedFeed::on_recorded(std::string_view topic, std::uint64_t log_ns, const std::vector<std::uint8_t>& json) {
  const auto& all = foxglove::derived_channels();
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].topic == topic) {
      publish(i, log_ns, std::string_view(reinterpret_cast<const char*>(json.data()), json.size()));
      return true;
    }
  return false;
}

void DerivedFeed::publish(std::size_t derived_id, std::uint64_t log_ns, std::string_view json) {
  ++published_;
  server_.publish(first_id_ + static_cast<std::uint32_t>(derived_id), log_ns,
                  std::make_shared<const std::vector<std::uint8_t>>(json.begin(), json.end()));
}

std::uint64_t DerivedFeed::undecodable() const {
  std::lock_guard lock(mu_);
  return derived_.undecodable();
}

}  // namespace despin::console
