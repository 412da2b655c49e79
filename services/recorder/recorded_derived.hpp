// The derived Foxglove channels in the recording (docs/console.md, "Derived channels"): the
// recorder's writer thread hands every sample it has written to RecordedDerived, which makes
// the same four channels the console advertises (common/foxglove/derived_channels.hpp:
// /despin/tf, /despin/scene/target, /despin/scene/pulse, /despin/log; "json" messages with
// @foxglove/schemas' JSON Schemas) and writes them beside the raw ones, with the log and
// publish times of the sample they come from. So a recording opens in Foxglove with a 3D view.
// Off the DDS take path: its cost is on the writer thread only.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "foxglove/derived_channels.hpp"
#include "mcap/message_sink.hpp"

namespace despin::ground {

class RecordedDerived {
 public:
  // Registers the derived schemas and channels on sink.
  explicit RecordedDerived(mcap::MessageSink& sink);
  // One sample just written (topic, raw CDR, its times). Throws what the sink throws.
  void on_written(std::string_view topic, std::span<const std::uint8_t> cdr, std::uint64_t log_time_ns,
                  std::uint64_t publish_time_ns);
  std::uint64_t written() const { return written_; }

 private:
  mcap::MessageSink& sink_;
  foxglove::DerivedChannels derived_;
  std::vector<std::uint16_t> channel_;   // by DerivedId
  std::vector<std::uint32_t> sequence_;  // by DerivedId
  std::uint64_t written_ = 0;
};

}  // namespace despin::ground
