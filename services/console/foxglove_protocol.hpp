// The Foxglove WebSocket protocol, subprotocol foxglove.websocket.v1, as despin-console speaks
// it (docs/console.md): the server's JSON messages (serverInfo, advertise, unadvertise,
// status), the binary messageData frame, and the client's subscribe/unsubscribe requests
// parsed and checked against one client's subscription table. No sockets here: the
// WebSocket server (ws_server.hpp) carries the bytes, the tests call these directly.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace despin::console {

inline constexpr std::string_view kSubprotocol = "foxglove.websocket.v1";

struct ChannelInfo {
  std::uint32_t id = 0;
  std::string topic;            // "despin_TwinState"
  std::string encoding;         // "cdr"
  std::string schema_name;      // "despin::TwinState"
  std::string schema;           // the whole idl/despin.idl
  std::string schema_encoding;  // "omgidl"
};

enum class StatusLevel { Info = 0, Warning = 1, Error = 2 };

std::string server_info_json(std::string_view name, std::string_view session_id,
                             const std::vector<std::string>& capabilities = {});
std::string advertise_json(const std::vector<ChannelInfo>& channels);
std::string unadvertise_json(const std::vector<std::uint32_t>& channel_ids);
std::string status_json(StatusLevel level, std::string_view message);

// Binary messageData: opcode 0x01, uint32 subscription id, uint64 log time [ns], payload
// (all little endian).
std::vector<std::uint8_t> message_data_frame(std::uint32_t subscription_id, std::uint64_t log_time_ns,
                                             std::span<const std::uint8_t> payload);

// One client's subscriptions: subscription id -> channel id, at most one per channel.
class Subscriptions {
 public:
  static constexpr std::size_t kMaxSubscriptions = 1024;  // a flood beyond this is refused

  // Applies one text message from the client. `advertised` says whether a channel id is on
  // offer. Returns the problems to report back as status messages (empty: all applied).
  // A malformed message or an unknown op changes nothing. `added` (optional) receives the
  // (subscription id, channel id) of each new subscription.
  std::vector<std::string> apply(std::string_view text, const std::function<bool(std::uint32_t)>& advertised,
                                 std::vector<std::pair<std::uint32_t, std::uint32_t>>* added = nullptr);

  // The subscription on a channel, or -1.
  std::int64_t subscription_of(std::uint32_t channel_id) const;
  // Drops the subscriptions of channels that were unadvertised.
  void drop_channel(std::uint32_t channel_id);
  std::size_t size() const { return by_id_.size(); }

 private:
  std::map<std::uint32_t, std::uint32_t> by_id_;       // subscription -> channel
  std::map<std::uint32_t, std::uint32_t> by_channel_;  // channel -> subscription
};

}  // namespace despin::console
