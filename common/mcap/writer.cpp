#include "mcap/writer.hpp"

#include <zstd.h>

#include <algorithm>
#include <stdexcept>

namespace despin::mcap {

const char* compression_name(Compression c) { return c == Compression::Zstd ? "zstd" : ""; }

Compression parse_compression(const std::string& s) {
  if (s == "zstd") return Compression::Zstd;
  if (s == "none" || s.empty()) return Compression::None;
  throw std::invalid_argument("compression \"" + s + "\": allowed values are zstd, none");
}

Writer::Writer(const std::string& path, WriterOptions options)
    : Writer(std::make_unique<FileSink>(path), std::move(options)) {}

Writer::Writer(std::unique_ptr<ByteSink> sink, WriterOptions options) : sink_(std::move(sink)), opt_(std::move(options)) {
  if (opt_.zstd_level < 1 || opt_.zstd_level > 19)
    throw std::invalid_argument("zstd_level " + std::to_string(opt_.zstd_level) + ": allowed range 1..19");
  if (opt_.chunk_size_bytes == 0) throw std::invalid_argument("chunk_size_bytes 0: must be at least 1");
  Bytes b(kMagic.begin(), kMagic.end());
  encode(b, Header{opt_.profile, opt_.library});
  emit(b);
  sink_->flush();
}

Writer::~Writer() {
  try {
    close();
  } catch (...) {
    // A destructor cannot report: call close() explicitly to see errors.
  }
}

std::uint64_t Writer::size_estimate() const {
  std::uint64_t open = 0;
  if (!chunk_.empty()) {
    // Chunk prefix and header, records (zstd output can exceed its input by its bound),
    // one MessageIndex per channel, and the ChunkIndex this chunk will add.
    open = kRecordPrefix + 32 + 4 + ZSTD_compressBound(chunk_.size()) + 16 * pending_entries_ +
           chunk_index_.size() * (kRecordPrefix + 6) + kRecordPrefix + 64 + 10 * chunk_index_.size();
  }
  const std::uint64_t stats = kRecordPrefix + 46 + 10 * (channels_.size() + 1);
  const std::uint64_t tail = 13 + 5 * (kRecordPrefix + 17) + kRecordPrefix + kFooterContent + kMagic.size();
  return offset_ + open + summary_bytes_ + stats + tail;
}

void Writer::emit(const Bytes& b) {
  sink_->write(b);
  data_crc_ = crc32(b, data_crc_);
  offset_ += b.size();
}

std::uint16_t Writer::add_schema(const Schema& schema) {
  if (closed_) throw std::logic_error("mcap::Writer: add_schema after close");
  Schema s = schema;
  if (s.id == 0) {
    std::uint16_t next = 1;
    for (const auto& x : schemas_) next = std::max<std::uint16_t>(next, static_cast<std::uint16_t>(x.id + 1));
    s.id = next;
  }
  for (const auto& x : schemas_)
    if (x.id == s.id) throw std::invalid_argument("mcap::Writer: schema id " + std::to_string(s.id) + " already used");
  Bytes b;
  encode(b, s);
  emit(b);
  summary_bytes_ += b.size();
  schemas_.push_back(s);
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  return s.id;
}

std::uint16_t Writer::add_channel(const Channel& channel) {
  if (closed_) throw std::logic_error("mcap::Writer: add_channel after close");
  Channel c = channel;
  if (c.schema_id != 0 && std::none_of(schemas_.begin(), schemas_.end(), [&](const Schema& s) { return s.id == c.schema_id; }))
    throw std::invalid_argument("mcap::Writer: channel \"" + c.topic + "\" refers to unknown schema id " +
                                std::to_string(c.schema_id));
  if (c.id == 0) {
    std::uint16_t next = 0;
    for (const auto& x : channels_) next = std::max<std::uint16_t>(next, static_cast<std::uint16_t>(x.id + 1));
    c.id = next;
  }
  for (const auto& x : channels_)
    if (x.id == c.id) throw std::invalid_argument("mcap::Writer: channel id " + std::to_string(c.id) + " already used");
  Bytes b;
  encode(b, c);
  emit(b);
  summary_bytes_ += b.size();
  channels_.push_back(c);
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  return c.id;
}

void Writer::write(const MessageRef& m) {
  if (closed_) throw std::logic_error("mcap::Writer: write after close");
  if (std::none_of(channels_.begin(), channels_.end(), [&](const Channel& c) { return c.id == m.channel_id; }))
    throw std::invalid_argument("mcap::Writer: message on unknown channel id " + std::to_string(m.channel_id));
  if (chunk_.empty()) {
    chunk_start_ = m.log_time_ns;
    chunk_end_ = m.log_time_ns;
  }
  chunk_index_[m.channel_id].emplace_back(m.log_time_ns, chunk_.size());
  ++pending_entries_;
  encode_message(chunk_, m.channel_id, m.sequence, m.log_time_ns, m.publish_time_ns, m.data);
  chunk_start_ = std::min(chunk_start_, m.log_time_ns);
  chunk_end_ = std::max(chunk_end_, m.log_time_ns);

  if (stats_.message_count == 0) {
    stats_.message_start_time = m.log_time_ns;
    stats_.message_end_time = m.log_time_ns;
  }
  ++stats_.message_count;
  stats_.message_start_time = std::min(stats_.message_start_time, m.log_time_ns);
  stats_.message_end_time = std::max(stats_.message_end_time, m.log_time_ns);
  ++stats_.channel_message_counts[m.channel_id];

  if (chunk_.size() >= opt_.chunk_size_bytes) close_chunk();
}

void Writer::close_chunk() {
  if (chunk_.empty()) return;
  const std::uint32_t crc = crc32(chunk_);
  std::span<const std::uint8_t> records = chunk_;
  Bytes compressed;
  if (opt_.compression == Compression::Zstd) {
    compressed.resize(ZSTD_compressBound(chunk_.size()));
    const std::size_t n = ZSTD_compress(compressed.data(), compressed.size(), chunk_.data(), chunk_.size(), opt_.zstd_level);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("mcap::Writer: zstd compression failed: ") + ZSTD_getErrorName(n));
    compressed.resize(n);
    records = compressed;
  }

  ChunkIndex ci;
  ci.message_start_time = chunk_start_;
  ci.message_end_time = chunk_end_;
  ci.chunk_start_offset = offset_;
  ci.compression = compression_name(opt_.compression);
  ci.compressed_size = records.size();
  ci.uncompressed_size = chunk_.size();

  Bytes& b = scratch_;
  b.clear();
  put_u8(b, static_cast<std::uint8_t>(Op::Chunk));
  put_u64(b, 8 + 8 + 8 + 4 + 4 + ci.compression.size() + 8 + records.size());
  put_u64(b, chunk_start_);
  put_u64(b, chunk_end_);
  put_u64(b, chunk_.size());
  put_u32(b, crc);
  put_string(b, ci.compression);
  put_u64(b, records.size());
  put_raw(b, records.data(), records.size());
  ci.chunk_length = b.size();

  const std::size_t index_start = b.size();
  for (const auto& [channel, entries] : chunk_index_) {
    ci.message_index_offsets[channel] = offset_ + b.size();
    encode_message_index(b, channel, entries);
  }
  ci.message_index_length = b.size() - index_start;

  emit(b);   // chunk and its indexes in one write
  summary_bytes_ += kRecordPrefix + 64 + 10 * ci.message_index_offsets.size() + ci.compression.size();
  pending_entries_ = 0;
  chunk_indexes_.push_back(std::move(ci));
  stats_.chunk_count = static_cast<std::uint32_t>(chunk_indexes_.size());
  chunk_.clear();
  chunk_index_.clear();
}

void Writer::add_metadata(const Metadata& metadata) {
  if (closed_) throw std::logic_error("mcap::Writer: add_metadata after close");
  close_chunk();  // a Metadata record never sits inside a chunk
  Bytes b;
  encode(b, metadata);
  const MetadataIndex index{offset_, b.size(), metadata.name};
  emit(b);
  Bytes i;
  encode(i, index);
  summary_bytes_ += i.size();
  metadata_indexes_.push_back(index);
  stats_.metadata_count = static_cast<std::uint32_t>(metadata_indexes_.size());
}

void Writer::flush() {
  if (closed_) return;
  close_chunk();
  sink_->flush();
}

void Writer::close() {
  if (closed_) return;
  closed_ = true;
  close_chunk();
  Bytes b;
  encode_data_end(b, data_crc_);
  sink_->write(b);
  offset_ += b.size();

  // Summary section: one group per record kind, each located by a SummaryOffset.
  const std::uint64_t summary_start = offset_;
  Bytes s;
  std::vector<SummaryOffset> groups;
  auto group = [&](Op op, auto&& body) {
    const std::size_t start = s.size();
    body();
    if (s.size() > start) groups.push_back({static_cast<std::uint8_t>(op), summary_start + start, s.size() - start});
  };
  group(Op::Schema, [&] { for (const auto& x : schemas_) encode(s, x); });
  group(Op::Channel, [&] { for (const auto& x : channels_) encode(s, x); });
  group(Op::Statistics, [&] { encode(s, stats_); });
  group(Op::ChunkIndex, [&] { for (const auto& x : chunk_indexes_) encode(s, x); });
  group(Op::MetadataIndex, [&] { for (const auto& x : metadata_indexes_) encode(s, x); });
  const std::uint64_t summary_offset_start = summary_start + s.size();
  for (const auto& g : groups) encode(s, g);

  put_u8(s, static_cast<std::uint8_t>(Op::Footer));
  put_u64(s, kFooterContent);
  put_u64(s, summary_start);
  put_u64(s, summary_offset_start);
  put_u32(s, crc32(s));   // everything from the summary start up to this field
  put_raw(s, kMagic.data(), kMagic.size());
  sink_->write(s);
  offset_ += s.size();
  sink_->flush();
  sink_->close();
}

}  // namespace despin::mcap
