// MCAP reader: checks the file against the specification and iterates its messages.
//
// Opening checks the magic at both ends, the Footer, the summary CRC and the summary
// (located through the SummaryOffsets). verify() then walks the whole data section and
// checks every record: the Header first, every Chunk's CRC-32 and decompressed size,
// every MessageIndex entry pointing at a Message of its channel and log time, every
// ChunkIndex matching its Chunk, the Statistics matching what was found, and the
// DataEnd CRC of the data section. Any defect throws FormatError naming the record,
// its file offset and the field.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mcap/records.hpp"

namespace despin::mcap {

// The uncompressed records of a chunk (zstd or none), checked against its size and CRC.
Bytes decompress_chunk(const ChunkHeader& chunk, std::uint64_t file_offset);

struct VerifyReport {
  std::uint64_t messages = 0;
  std::uint64_t chunks = 0;
  std::uint64_t message_index_entries = 0;
  std::map<std::string, std::uint64_t> messages_per_topic;
};

class Reader {
 public:
  explicit Reader(Bytes file, std::string name = "<memory>");
  static Reader open(const std::string& path);

  const Header& header() const { return header_; }
  const Footer& footer() const { return footer_; }
  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  const std::optional<Statistics>& statistics() const { return statistics_; }
  const std::vector<ChunkIndex>& chunk_indexes() const { return chunk_indexes_; }
  const std::vector<SummaryOffset>& summary_offsets() const { return summary_offsets_; }
  const std::vector<MetadataIndex>& metadata_indexes() const { return metadata_indexes_; }
  // The Metadata records named `name`, read through the summary's MetadataIndex records.
  std::vector<Metadata> metadata(const std::string& name) const;
  const Bytes& bytes() const { return file_; }

  VerifyReport verify() const;

  // Every message in file order (chunk by chunk, records in chunk order).
  void for_each_message(const std::function<void(const Channel&, const Message&)>& fn) const;
  // Messages of one channel id located through the chunk and message indexes (index path).
  std::vector<Message> messages_by_index(std::uint16_t channel_id) const;
  // Number of messages a chunk holds, from its MessageIndex records.
  std::uint64_t chunk_message_count(const ChunkIndex& ci) const;

 private:
  std::string where(std::uint64_t offset) const;
  Bytes file_;
  std::string name_;
  Header header_;
  Footer footer_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::optional<Statistics> statistics_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<SummaryOffset> summary_offsets_;
  std::vector<MetadataIndex> metadata_indexes_;
};

}  // namespace despin::mcap
