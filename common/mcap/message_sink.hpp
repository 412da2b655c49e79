// What a recorder hands messages to: the MCAP writer, a size/duration splitting writer,
// or a counting sink in tests that need no disk.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "mcap/records.hpp"

namespace despin::mcap {

struct MessageRef {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  std::span<const std::uint8_t> data;
};

class MessageSink {
 public:
  virtual ~MessageSink() = default;
  // Registers a schema / channel; id 0 asks for the next free id. Returns the id used.
  virtual std::uint16_t add_schema(const Schema& schema) = 0;
  virtual std::uint16_t add_channel(const Channel& channel) = 0;
  virtual void write(const MessageRef& message) = 0;
  // Writes a Metadata record (outside any chunk, indexed in the summary).
  virtual void add_metadata(const Metadata& metadata) = 0;
  // Makes everything written so far durable against a kill of this process.
  virtual void flush() = 0;
  // Finishes the output (summary, footer); nothing may be written afterwards.
  virtual void close() = 0;
};

// Counts what it receives (per channel and in bytes) and keeps nothing.
class CountingSink : public MessageSink {
 public:
  std::uint16_t add_schema(const Schema& s) override { return s.id ? s.id : ++schemas_; }
  std::uint16_t add_channel(const Channel& c) override { return c.id ? c.id : ++channels_; }
  void write(const MessageRef& m) override {
    ++counts_[m.channel_id];
    ++messages_;
    bytes_ += m.data.size();
  }
  void add_metadata(const Metadata& m) override { metadata_.push_back(m); }
  void flush() override { ++flushes_; }
  void close() override { closed_ = true; }

  std::uint64_t messages() const { return messages_; }
  std::uint64_t bytes() const { return bytes_; }
  std::uint64_t count(std::uint16_t channel) const {
    auto it = counts_.find(channel);
    return it == counts_.end() ? 0 : it->second;
  }
  std::uint64_t flushes() const { return flushes_; }
  bool closed() const { return closed_; }
  const std::vector<Metadata>& metadata() const { return metadata_; }

 private:
  std::uint16_t schemas_ = 0, channels_ = 0;
  std::map<std::uint16_t, std::uint64_t> counts_;
  std::uint64_t messages_ = 0, bytes_ = 0, flushes_ = 0;
  bool closed_ = false;
  std::vector<Metadata> metadata_;
};

}  // namespace despin::mcap
