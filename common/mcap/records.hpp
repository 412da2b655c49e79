// MCAP records (public MCAP specification, version 0): opcodes, the record structs
// despin writes and reads, and their binary encoding. A record is
//   opcode u8 | content length u64 | content
// with every integer little endian, strings and byte arrays prefixed by a uint32 length,
// maps and arrays prefixed by their uint32 length in bytes.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "mcap/byte_io.hpp"

namespace despin::mcap {

// "\x89MCAP0\r\n": leads and ends every file.
inline constexpr std::array<std::uint8_t, 8> kMagic = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum class Op : std::uint8_t {
  Header = 0x01,
  Footer = 0x02,
  Schema = 0x03,
  Channel = 0x04,
  Message = 0x05,
  Chunk = 0x06,
  MessageIndex = 0x07,
  ChunkIndex = 0x08,
  Attachment = 0x09,
  AttachmentIndex = 0x0A,
  Statistics = 0x0B,
  Metadata = 0x0C,
  MetadataIndex = 0x0D,
  SummaryOffset = 0x0E,
  DataEnd = 0x0F,
};

inline constexpr std::size_t kRecordPrefix = 1 + 8;   // opcode + length
inline constexpr std::size_t kFooterContent = 8 + 8 + 4;

struct Header {
  std::string profile;
  std::string library;
};

struct Schema {
  std::uint16_t id = 0;   // 0 is reserved ("no schema")
  std::string name;       // e.g. "despin::TwinState"
  std::string encoding;   // e.g. "omgidl"
  std::string data;       // e.g. the IDL text
};

struct Channel {
  std::uint16_t id = 0;
  std::uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;   // e.g. "cdr"
  std::map<std::string, std::string> metadata;
};

struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time_ns = 0;
  std::uint64_t publish_time_ns = 0;
  Bytes data;
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t chunk_start_offset = 0;
  std::uint64_t chunk_length = 0;   // whole Chunk record, prefix included
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0;
  std::uint64_t uncompressed_size = 0;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0;
  std::uint32_t attachment_count = 0;
  std::uint32_t metadata_count = 0;
  std::uint32_t chunk_count = 0;
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct SummaryOffset {
  std::uint8_t group_opcode = 0;
  std::uint64_t group_start = 0;
  std::uint64_t group_length = 0;
};

// A Metadata record (name and string pairs, in the data section outside chunks) and the
// MetadataIndex the summary holds for it.
struct Metadata {
  std::string name;
  std::map<std::string, std::string> metadata;
};

struct MetadataIndex {
  std::uint64_t offset = 0;   // of the Metadata record's opcode
  std::uint64_t length = 0;   // whole record, prefix included
  std::string name;
};

struct Footer {
  std::uint64_t summary_start = 0;
  std::uint64_t summary_offset_start = 0;
  std::uint32_t summary_crc = 0;
};

struct ChunkHeader {
  std::uint64_t message_start_time = 0;
  std::uint64_t message_end_time = 0;
  std::uint64_t uncompressed_size = 0;
  std::uint32_t uncompressed_crc = 0;
  std::string compression;
  std::span<const std::uint8_t> records;   // compressed bytes, view into the source
};

// A record seen in a byte range: opcode and content view.
struct RecordView {
  Op op;
  std::span<const std::uint8_t> content;
  std::size_t offset;   // of the opcode, within the scanned range
};

// Encoders append one complete record (opcode, length, content) to out.
void encode(Bytes& out, const Header& r);
void encode(Bytes& out, const Schema& r);
void encode(Bytes& out, const Channel& r);
void encode(Bytes& out, const Message& r);
void encode_message(Bytes& out, std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                    std::uint64_t publish_time_ns, std::span<const std::uint8_t> data);
void encode(Bytes& out, const ChunkIndex& r);
void encode(Bytes& out, const Statistics& r);
void encode(Bytes& out, const SummaryOffset& r);
void encode(Bytes& out, const Metadata& r);
void encode(Bytes& out, const MetadataIndex& r);
void encode_message_index(Bytes& out, std::uint16_t channel_id,
                          const std::vector<std::pair<std::uint64_t, std::uint64_t>>& entries);
void encode_data_end(Bytes& out, std::uint32_t data_section_crc);

// Decoders parse a record's content (throw FormatError naming the field on any defect).
Header decode_header(std::span<const std::uint8_t> c);
Schema decode_schema(std::span<const std::uint8_t> c);
Channel decode_channel(std::span<const std::uint8_t> c);
Message decode_message(std::span<const std::uint8_t> c);
ChunkHeader decode_chunk(std::span<const std::uint8_t> c);
std::vector<std::pair<std::uint64_t, std::uint64_t>> decode_message_index(std::span<const std::uint8_t> c,
                                                                         std::uint16_t& channel_id);
ChunkIndex decode_chunk_index(std::span<const std::uint8_t> c);
Statistics decode_statistics(std::span<const std::uint8_t> c);
SummaryOffset decode_summary_offset(std::span<const std::uint8_t> c);
Footer decode_footer(std::span<const std::uint8_t> c);
Metadata decode_metadata(std::span<const std::uint8_t> c);
MetadataIndex decode_metadata_index(std::span<const std::uint8_t> c);
std::uint32_t decode_data_end(std::span<const std::uint8_t> c);

// Reads the record starting at data[pos]: returns false (and leaves pos) when the range
// ends before the record does (truncation); otherwise fills rec and advances pos.
bool next_record(std::span<const std::uint8_t> data, std::size_t& pos, RecordView& rec);

// CRC-32 (ISO-HDLC, as zlib's crc32) of bytes, continuing from crc.
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

const char* op_name(Op op);

}  // namespace despin::mcap
