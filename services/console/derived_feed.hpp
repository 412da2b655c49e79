// The console's derived Foxglove channels (common/foxglove/derived_channels.hpp): advertised
// beside the raw DDS topics (ids after theirs, encoding "json", schemaEncoding "jsonschema",
// the schema = @foxglove/schemas' JSON Schema), made from every raw sample the console
// forwards, and published through the same server (history included; the target mesh's
// channel is latched there, so a page or Foxglove joining late still gets the mesh).
// --mcap: a recording that holds the derived channels (the recorder writes them) is served
// as recorded; one without them is derived as it plays. Thread-safe.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "foxglove/derived_channels.hpp"
#include "foxglove_protocol.hpp"
#include "ws_server.hpp"

namespace despin::console {

class DerivedFeed {
 public:
  // Channel ids first_id .. first_id + 3; `derive`: make them from the raw samples.
  DerivedFeed(std::uint32_t first_id, WsServer& server, bool derive);

  const std::vector<ChannelInfo>& channels() const { return channels_; }
  bool owns(std::uint32_t id) const { return id >= first_id_ && id < first_id_ + channels_.size(); }
  // A raw sample of a despin topic, as forwarded: what it derives is appended to `out` (for
  // the server's batch publish).
  void on_raw(std::string_view topic, const std::vector<std::uint8_t>& cdr, std::uint64_t log_time_ns,
              std::vector<OutgoingSample>& out);
  // A recorded message of a derived topic (--mcap); false: not a derived topic.
  bool on_recorded(std::string_view topic, std::uint64_t log_time_ns, const std::vector<std::uint8_t>& json);
  std::uint64_t published() const { return published_.load(); }
  std::uint64_t undecodable() const;

 private:
  void publish(std::size_t derived_id, std::uint64_t log_time_ns, std::string_view json);
  std::uint32_t first_id_;
  WsServer& server_;
  bool derive_;
  std::vector<ChannelInfo> channels_;
  mutable std::mutex mu_;
  foxglove::DerivedChannels derived_;
  std::atomic<std::uint64_t> published_{0};
};

}  // namespace despin::console
