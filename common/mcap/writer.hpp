// MCAP writer: Header, Schema and Channel records in the data section, messages in
// chunks (zstd or uncompressed, CRC-32 of the uncompressed records) each followed by its
// MessageIndex records, then DataEnd (CRC-32 of the data section), the summary (schemas,
// channels, Statistics, ChunkIndexes), SummaryOffsets, Footer (summary CRC) and magic.
//
// Crash safety: a chunk and its message indexes reach the sink in one write when the
// chunk closes (full, or flush()); with a FileSink that write is in the kernel when it
// returns, so a process killed later loses only the chunk still open.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mcap/message_sink.hpp"
#include "mcap/records.hpp"
#include "mcap/sink.hpp"

namespace despin::mcap {

enum class Compression { None, Zstd };

// "zstd" or "" (the MCAP compression field); parse_compression accepts "zstd" and "none".
const char* compression_name(Compression c);
Compression parse_compression(const std::string& s);

struct WriterOptions {
  Compression compression = Compression::Zstd;
  std::size_t chunk_size_bytes = 1u << 20;   // close a chunk when its records reach this
  int zstd_level = 1;                        // 1..19
  std::string profile;                       // Header profile ("" = none)
  std::string library = "despin-mcap";
};

class Writer : public MessageSink {
 public:
  Writer(std::unique_ptr<ByteSink> sink, WriterOptions options = {});
  // Opens path (FileSink) for writing.
  Writer(const std::string& path, WriterOptions options = {});
  ~Writer() override;
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  std::uint16_t add_schema(const Schema& schema) override;
  std::uint16_t add_channel(const Channel& channel) override;
  void write(const MessageRef& message) override;
  void write(const Message& m) {
    write(MessageRef{m.channel_id, m.sequence, m.log_time_ns, m.publish_time_ns, m.data});
  }
  void add_metadata(const Metadata& metadata) override;  // closes the open chunk first
  void flush() override;   // closes the open chunk (if any) and flushes the sink
  void close() override;

  // Upper bound of the file size if closed now: bytes emitted, the open chunk
  // uncompressed with its message indexes, and the summary, footer and magic.
  std::uint64_t size_estimate() const;
  // Bytes one more message record of this payload size adds (record and index entry).
  static std::uint64_t message_cost(std::size_t payload_bytes) { return kRecordPrefix + 22 + payload_bytes + 16; }
  const Statistics& statistics() const { return stats_; }
  ByteSink& sink() { return *sink_; }

 private:
  void emit(const Bytes& b);
  void close_chunk();

  std::unique_ptr<ByteSink> sink_;
  WriterOptions opt_;
  bool closed_ = false;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;

  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;
  Statistics stats_;

  Bytes chunk_;   // uncompressed records of the open chunk
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  Bytes scratch_;
  std::uint64_t pending_entries_ = 0;
  std::uint64_t summary_bytes_ = 0;   // schemas, channels and chunk indexes in the summary
};

}  // namespace despin::mcap
