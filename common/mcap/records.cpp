#include "mcap/records.hpp"

#include <zlib.h>

#include <algorithm>

namespace despin::mcap {
namespace {

// Starts a record: opcode and a length placeholder; returns the content start.
std::size_t begin(Bytes& out, Op op) {
  put_u8(out, static_cast<std::uint8_t>(op));
  const std::size_t len_pos = out.size();
  put_u64(out, 0);
  return len_pos;
}
void end(Bytes& out, std::size_t len_pos) { patch_u64(out, len_pos, out.size() - len_pos - 8); }


void put_u16_u64_map(Bytes& out, const std::map<std::uint16_t, std::uint64_t>& m) {
  put_u32(out, static_cast<std::uint32_t>(m.size() * 10));
  for (const auto& [k, v] : m) {
    put_u16(out, k);
    put_u64(out, v);
  }
}

std::map<std::uint16_t, std::uint64_t> get_u16_u64_map(Cursor& c, const char* what) {
  const std::uint32_t n = c.u32();
  Cursor m(c.take(n, what), what);
  std::map<std::uint16_t, std::uint64_t> out;
  while (!m.done()) {
    const std::uint16_t k = m.u16();
    out[k] = m.u64();
  }
  return out;
}

// Writes a map<string, string> of the spec: its byte length, then key and value strings.
void put_string_map(Bytes& out, const std::map<std::string, std::string>& m) {
  std::size_t n = 0;
  for (const auto& [k, v] : m) n += 8 + k.size() + v.size();
  put_u32(out, static_cast<std::uint32_t>(n));
  for (const auto& [k, v] : m) {
    put_string(out, k);
    put_string(out, v);
  }
}

// A map<string, string> of the spec: its byte length, then key and value strings in turn.
std::map<std::string, std::string> get_string_map(Cursor& c, const char* what) {
  const std::uint32_t n = c.u32();
  Cursor m(c.take(n, what), what);
  std::map<std::string, std::string> out;
  while (!m.done()) {
    std::string k = m.string("metadata key");
    out[k] = m.string("metadata value");
  }
  return out;
}

}  // namespace

void encode(Bytes& out, const Header& r) {
  const auto p = begin(out, Op::Header);
  put_string(out, r.profile);
  put_string(out, r.library);
  end(out, p);
}

void encode(Bytes& out, const Schema& r) {
  const auto p = begin(out, Op::Schema);
  put_u16(out, r.id);
  put_string(out, r.name);
  put_string(out, r.encoding);
  put_string(out, r.data);
  end(out, p);
}

void encode(Bytes& out, const Channel& r) {
  const auto p = begin(out, Op::Channel);
  put_u16(out, r.id);
  put_u16(out, r.schema_id);
  put_string(out, r.topic);
  put_string(out, r.message_encoding);
  put_string_map(out, r.metadata);
  end(out, p);
}

void encode_message(Bytes& out, std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time_ns,
                    std::uint64_t publish_time_ns, std::span<const std::uint8_t> data) {
  put_u8(out, static_cast<std::uint8_t>(Op::Message));
  put_u64(out, 2 + 4 + 8 + 8 + data.size());
  put_u16(out, channel_id);
  put_u32(out, sequence);
  put_u64(out, log_time_ns);
  put_u64(out, publish_time_ns);
  put_raw(out, data.data(), data.size());
}

void encode(Bytes& out, const Message& r) {
  encode_message(out, r.channel_id, r.sequence, r.log_time_ns, r.publish_time_ns, r.data);
}

void encode(Bytes& out, const ChunkIndex& r) {
  const auto p = begin(out, Op::ChunkIndex);
  put_u64(out, r.message_start_time);
  put_u64(out, r.message_end_time);
  put_u64(out, r.chunk_start_offset);
  put_u64(out, r.chunk_length);
  put_u16_u64_map(out, r.message_index_offsets);
  put_u64(out, r.message_index_length);
  put_string(out, r.compression);
  put_u64(out, r.compressed_size);
  put_u64(out, r.uncompressed_size);
  end(out, p);
}

void encode(Bytes& out, const Statistics& r) {
  const auto p = begin(out, Op::Statistics);
  put_u64(out, r.message_count);
  put_u16(out, r.schema_count);
  put_u32(out, r.channel_count);
  put_u32(out, r.attachment_count);
  put_u32(out, r.metadata_count);
  put_u32(out, r.chunk_count);
  put_u64(out, r.message_start_time);
  put_u64(out, r.message_end_time);
  put_u16_u64_map(out, r.channel_message_counts);
  end(out, p);
}

void encode(Bytes& out, const SummaryOffset& r) {
  const auto p = begin(out, Op::SummaryOffset);
  put_u8(out, r.group_opcode);
  put_u64(out, r.group_start);
  put_u64(out, r.group_length);
  end(out, p);
}

void encode(Bytes& out, const Metadata& r) {
  const auto p = begin(out, Op::Metadata);
  put_string(out, r.name);
  put_string_map(out, r.metadata);
  end(out, p);
}

void encode(Bytes& out, const MetadataIndex& r) {
  const auto p = begin(out, Op::MetadataIndex);
  put_u64(out, r.offset);
  put_u64(out, r.length);
  put_string(out, r.name);
  end(out, p);
}

void encode_message_index(Bytes& out, std::uint16_t channel_id,
                          const std::vector<std::pair<std::uint64_t, std::uint64_t>>& entries) {
  const auto p = begin(out, Op::MessageIndex);
  put_u16(out, channel_id);
  put_u32(out, static_cast<std::uint32_t>(entries.size() * 16));
  for (const auto& [t, off] : entries) {
    put_u64(out, t);
    put_u64(out, off);
  }
  end(out, p);
}

void encode_data_end(Bytes& out, std::uint32_t data_section_crc) {
  const auto p = begin(out, Op::DataEnd);
  put_u32(out, data_section_crc);
  end(out, p);
}

Header decode_header(std::span<const std::uint8_t> s) {
  Cursor c(s, "Header");
  Header h;
  h.profile = c.string("profile");
  h.library = c.string("library");
  return h;
}

Schema decode_schema(std::span<const std::uint8_t> s) {
  Cursor c(s, "Schema");
  Schema r;
  r.id = c.u16();
  r.name = c.string("name");
  r.encoding = c.string("encoding");
  r.data = c.string("data");
  return r;
}

Channel decode_channel(std::span<const std::uint8_t> s) {
  Cursor c(s, "Channel");
  Channel r;
  r.id = c.u16();
  r.schema_id = c.u16();
  r.topic = c.string("topic");
  r.message_encoding = c.string("message_encoding");
  r.metadata = get_string_map(c, "Channel metadata");
  return r;
}

Metadata decode_metadata(std::span<const std::uint8_t> s) {
  Cursor c(s, "Metadata");
  Metadata r;
  r.name = c.string("name");
  r.metadata = get_string_map(c, "Metadata pairs");
  return r;
}

MetadataIndex decode_metadata_index(std::span<const std::uint8_t> s) {
  Cursor c(s, "MetadataIndex");
  MetadataIndex r;
  r.offset = c.u64();
  r.length = c.u64();
  r.name = c.string("name");
  return r;
}

Message decode_message(std::span<const std::uint8_t> s) {
  Cursor c(s, "Message");
  Message r;
  r.channel_id = c.u16();
  r.sequence = c.u32();
  r.log_time_ns = c.u64();
  r.publish_time_ns = c.u64();
  auto d = c.rest();
  r.data.assign(d.begin(), d.end());
  return r;
}

ChunkHeader decode_chunk(std::span<const std::uint8_t> s) {
  Cursor c(s, "Chunk");
  ChunkHeader r;
  r.message_start_time = c.u64();
  r.message_end_time = c.u64();
  r.uncompressed_size = c.u64();
  r.uncompressed_crc = c.u32();
  r.compression = c.string("compression");
  const std::uint64_t n = c.u64();
  r.records = c.take(n, "records");
  if (!c.done()) throw FormatError("Chunk: " + std::to_string(c.remaining()) + " bytes after records");
  return r;
}

std::vector<std::pair<std::uint64_t, std::uint64_t>> decode_message_index(std::span<const std::uint8_t> s,
                                                                         std::uint16_t& channel_id) {
  Cursor c(s, "MessageIndex");
  channel_id = c.u16();
  const std::uint32_t n = c.u32();
  if (n % 16 != 0) throw FormatError("MessageIndex: records length " + std::to_string(n) + " is not a multiple of 16");
  Cursor a(c.take(n, "records"), "MessageIndex records");
  std::vector<std::pair<std::uint64_t, std::uint64_t>> out;
  while (!a.done()) {
    const std::uint64_t t = a.u64();
    out.emplace_back(t, a.u64());
  }
  return out;
}

ChunkIndex decode_chunk_index(std::span<const std::uint8_t> s) {
  Cursor c(s, "ChunkIndex");
  ChunkIndex r;
  r.message_start_time = c.u64();
  r.message_end_time = c.u64();
  r.chunk_start_offset = c.u64();
  r.chunk_length = c.u64();
  r.message_index_offsets = get_u16_u64_map(c, "message_index_offsets");
  r.message_index_length = c.u64();
  r.compression = c.string("compression");
  r.compressed_size = c.u64();
  r.uncompressed_size = c.u64();
  return r;
}

Statistics decode_statistics(std::span<const std::uint8_t> s) {
  Cursor c(s, "Statistics");
  Statistics r;
  r.message_count = c.u64();
  r.schema_count = c.u16();
  r.channel_count = c.u32();
  r.attachment_count = c.u32();
  r.metadata_count = c.u32();
  r.chunk_count = c.u32();
  r.message_start_time = c.u64();
  r.message_end_time = c.u64();
  r.channel_message_counts = get_u16_u64_map(c, "channel_message_counts");
  return r;
}

SummaryOffset decode_summary_offset(std::span<const std::uint8_t> s) {
  Cursor c(s, "SummaryOffset");
  SummaryOffset r;
  r.group_opcode = c.u8();
  r.group_start = c.u64();
  r.group_length = c.u64();
  return r;
}

Footer decode_footer(std::span<const std::uint8_t> s) {
  Cursor c(s, "Footer");
  Footer r;
  r.summary_start = c.u64();
  r.summary_offset_start = c.u64();
  r.summary_crc = c.u32();
  return r;
}

std::uint32_t decode_data_end(std::span<const std::uint8_t> s) {
  Cursor c(s, "DataEnd");
  return c.u32();
}

bool next_record(std::span<const std::uint8_t> data, std::size_t& pos, RecordView& rec) {
  // pos may come from an index in the file: past the end is "no record", never a wrap-around.
  if (pos > data.size() || data.size() - pos < kRecordPrefix) return false;
  std::uint64_t len = 0;
  for (int i = 0; i < 8; ++i) len |= static_cast<std::uint64_t>(data[pos + 1 + i]) << (8 * i);
  if (len > data.size() - pos - kRecordPrefix) return false;
  rec.op = static_cast<Op>(data[pos]);
  rec.offset = pos;
  rec.content = data.subspan(pos + kRecordPrefix, len);
  pos += kRecordPrefix + len;
  return true;
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  // zlib's crc32 takes uInt lengths: feed large ranges in pieces.
  std::size_t off = 0;
  while (off < bytes.size()) {
    const std::size_t n = std::min<std::size_t>(bytes.size() - off, 1u << 30);
    crc = static_cast<std::uint32_t>(::crc32(crc, bytes.data() + off, static_cast<uInt>(n)));
    off += n;
  }
  return crc;
}

const char* op_name(Op op) {
  switch (op) {
    case Op::Header: return "Header";
    case Op::Footer: return "Footer";
    case Op::Schema: return "Schema";
    case Op::Channel: return "Channel";
    case Op::Message: return "Message";
    case Op::Chunk: return "Chunk";
    case Op::MessageIndex: return "MessageIndex";
    case Op::ChunkIndex: return "ChunkIndex";
    case Op::Attachment: return "Attachment";
    case Op::AttachmentIndex: return "AttachmentIndex";
    case Op::Statistics: return "Statistics";
    case Op::Metadata: return "Metadata";
    case Op::MetadataIndex: return "MetadataIndex";
    case Op::SummaryOffset: return "SummaryOffset";
    case Op::DataEnd: return "DataEnd";
  }
  return "unknown";
}

}  // namespace despin::mcap
