#include "foxglove_protocol.hpp"

#include <nlohmann/json.hpp>

namespace despin::console {

using nlohmann::json;

std::string server_info_json(std::string_view name, std::string_view session_id, const std::vector<std::string>& capabilities) {
  return json{{"op", "serverInfo"},
              {"name", name},
              {"capabilities", capabilities},
              {"metadata", {{"despin", "despin-console"}}},
              {"sessionId", session_id}}
      .dump();
}

std::string advertise_json(const std::vector<ChannelInfo>& channels) {
  json list = json::array();
  for (const auto& c : channels)
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string unadvertise_json(const std::vector<std::uint32_t>& ids) {
  return json{{"op", "unadvertise"}, {"channelIds", ids}}.dump();
}

std::string status_json(StatusLevel level, std::string_view message) {
  return json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

std::vector<std::uint8_t> message_data_frame(std::uint32_t sub, std::uint64_t log_time_ns,
                                             std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> f(1 + 4 + 8 + payload.size());
  f[0] = 0x01;
  for (int i = 0; i < 4; ++i) f[1 + i] = static_cast<std::uint8_t>(sub >> (8 * i));
  for (int i = 0; i < 8; ++i) f[5 + i] = static_cast<std::uint8_t>(log_time_ns >> (8 * i));
  std::copy(payload.begin(), payload.end(), f.begin() + 13);
  return f;
}

namespace {
// A JSON number that fits a uint32.
bool as_u32(const json& v, std::uint32_t& out) {
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<std::int64_t>() >= 0)) return false;
  const auto x = v.get<std::uint64_t>();
  if (x > 0xffffffffull) return false;
  out = static_cast<std::uint32_t>(x);
  return true;
}
}  // namespace

std::vector<std::string> Subscriptions::apply(std::string_view text,
                                              const std::function<bool(std::uint32_t)>& advertised,
                                              std::vector<std::pair<std::uint32_t, std::uint32_t>>* added) {
  const json m = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (m.is_discarded() || !m.is_object()) return {"malformed message: not a JSON object"};
  if (!m.contains("op") || !m["op"].is_string()) return {"malformed message: no \"op\" string"};
  const std::string op = m["op"];
  std::vector<std::string> problems;
  if (op == "subscribe") {
    if (!m.contains("subscriptions") || !m["subscriptions"].is_array())
      return {"subscribe: \"subscriptions\" must be an array"};
    for (const auto& s : m["subscriptions"]) {
      std::uint32_t id = 0, channel = 0;
      if (!s.is_object() || !s.contains("id") || !s.contains("channelId") || !as_u32(s["id"], id) ||
          !as_u32(s["channelId"], channel)) {
        problems.push_back("subscribe: each subscription needs uint32 \"id\" and \"channelId\"");
        continue;
      }
      if (!advertised(channel)) {
        problems.push_back("subscribe: channel " + std::to_string(channel) + " is not advertised");
      } else if (by_id_.count(id)) {
        problems.push_back("subscribe: subscription id " + std::to_string(id) + " is already in use");
      } else if (by_channel_.count(channel)) {
        problems.push_back("subscribe: channel " + std::to_string(channel) + " already has subscription " +
                           std::to_string(by_channel_[channel]));
      } else if (by_id_.size() >= kMaxSubscriptions) {
        problems.push_back("subscribe: more than " + std::to_string(kMaxSubscriptions) + " subscriptions refused");
      } else {
        by_id_[id] = channel;
        by_channel_[channel] = id;
        if (added) added->emplace_back(id, channel);
      }
    }
  } else if (op == "unsubscribe") {
    if (!m.contains("subscriptionIds") || !m["subscriptionIds"].is_array())
      return {"unsubscribe: \"subscriptionIds\" must be an array"};
    for (const auto& v : m["subscriptionIds"]) {
      std::uint32_t id = 0;
      if (!as_u32(v, id)) {
        problems.push_back("unsubscribe: subscription ids are uint32");
      } else if (auto it = by_id_.find(id); it == by_id_.end()) {
        problems.push_back("unsubscribe: unknown subscription id " + std::to_string(id));
      } else {
        by_channel_.erase(it->second);
        by_id_.erase(it);
      }
    }
  } else {
    problems.push_back("unsupported op \"" + op + "\" (this server offers subscribe and unsubscribe)");
  }
  return problems;
}

std::int64_t Subscriptions::subscription_of(std::uint32_t channel_id) const {
  auto it = by_channel_.find(channel_id);
  return it == by_channel_.end() ? -1 : static_cast<std::int64_t>(it->second);
}

void Subscriptions::drop_channel(std::uint32_t channel_id) {
  auto it = by_channel_.find(channel_id);
  if (it == by_channel_.end()) return;
  by_id_.erase(it->second);
  by_channel_.erase(it);
}

}  // namespace despin::console
