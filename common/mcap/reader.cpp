#include "mcap/reader.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <set>

namespace despin::mcap {
namespace {

constexpr std::size_t kFooterRecord = kRecordPrefix + kFooterContent;

std::span<const std::uint8_t> sub(const Bytes& b, std::uint64_t from, std::uint64_t to) {
  return std::span<const std::uint8_t>(b).subspan(from, to - from);
}

}  // namespace

Reader Reader::open(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  Bytes b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return Reader(std::move(b), path);
}

std::string Reader::where(std::uint64_t offset) const { return name_ + ": offset " + std::to_string(offset); }

Reader::Reader(Bytes file, std::string name) : file_(std::move(file)), name_(std::move(name)) {
  const std::size_t n = file_.size();
  if (n < 2 * kMagic.size() + kFooterRecord)
    throw FormatError(name_ + ": " + std::to_string(n) + " bytes is too short for an MCAP file (truncated? try recover)");
  if (!std::equal(kMagic.begin(), kMagic.end(), file_.begin())) throw FormatError(name_ + ": leading magic missing");
  if (!std::equal(kMagic.begin(), kMagic.end(), file_.end() - kMagic.size()))
    throw FormatError(name_ + ": trailing magic missing (truncated? try recover)");

  const std::size_t footer_pos = n - kMagic.size() - kFooterRecord;
  std::size_t p = footer_pos;
  RecordView rec{};
  if (!next_record(file_, p, rec) || rec.op != Op::Footer || rec.content.size() != kFooterContent)
    throw FormatError(where(footer_pos) + ": Footer record expected before the trailing magic");
  footer_ = decode_footer(rec.content);

  p = kMagic.size();
  if (!next_record(file_, p, rec) || rec.op != Op::Header) throw FormatError(where(8) + ": Header record expected first");
  header_ = decode_header(rec.content);

  if (footer_.summary_start == 0) {
    // No summary: schemas and channels come from the data section.
    for_each_message([](const Channel&, const Message&) {});
    std::size_t q = kMagic.size();
    while (q < footer_pos && next_record(file_, q, rec)) {
      if (rec.op == Op::Schema) { auto s = decode_schema(rec.content); schemas_[s.id] = s; }
      if (rec.op == Op::Channel) { auto c = decode_channel(rec.content); channels_[c.id] = c; }
      if (rec.op == Op::DataEnd) break;
    }
    return;
  }
  if (footer_.summary_start < kMagic.size() || footer_.summary_start > footer_pos)
    throw FormatError(where(footer_pos) + ": Footer summary_start " + std::to_string(footer_.summary_start) + " out of range");
  const std::uint64_t offsets_start = footer_.summary_offset_start ? footer_.summary_offset_start : footer_pos;
  if (offsets_start < footer_.summary_start || offsets_start > footer_pos)
    throw FormatError(where(footer_pos) + ": Footer summary_offset_start " + std::to_string(footer_.summary_offset_start) +
                      " out of range");
  if (footer_.summary_crc != 0) {
    const auto crc = crc32(sub(file_, footer_.summary_start, footer_pos + kRecordPrefix + 16));
    if (crc != footer_.summary_crc) throw FormatError(where(footer_pos) + ": Footer summary_crc mismatch");
  }

  auto summary = sub(file_, 0, offsets_start);
  std::size_t q = footer_.summary_start;
  while (q < offsets_start) {
    const std::size_t at = q;
    if (!next_record(summary, q, rec)) throw FormatError(where(at) + ": summary record overruns the summary section");
    switch (rec.op) {
      case Op::Schema: { auto s = decode_schema(rec.content); schemas_[s.id] = s; break; }
      case Op::Channel: { auto c = decode_channel(rec.content); channels_[c.id] = c; break; }
      case Op::Statistics: statistics_ = decode_statistics(rec.content); break;
      case Op::ChunkIndex: chunk_indexes_.push_back(decode_chunk_index(rec.content)); break;
      case Op::MetadataIndex: metadata_indexes_.push_back(decode_metadata_index(rec.content)); break;
      default: break;   // attachment indexes: not used by despin
    }
  }
  auto offsets = sub(file_, 0, footer_pos);
  q = offsets_start;
  while (q < footer_pos) {
    const std::size_t at = q;
    if (!next_record(offsets, q, rec) || rec.op != Op::SummaryOffset)
      throw FormatError(where(at) + ": SummaryOffset record expected");
    summary_offsets_.push_back(decode_summary_offset(rec.content));
  }
}

void Reader::for_each_message(const std::function<void(const Channel&, const Message&)>& fn) const {
  std::map<std::uint16_t, Channel> channels;
  const std::size_t end = footer_.summary_start ? footer_.summary_start : file_.size() - kMagic.size() - kFooterRecord;
  auto data = sub(file_, 0, end);
  auto handle = [&](const RecordView& r, std::uint64_t at) {
    if (r.op == Op::Channel) {
      auto c = decode_channel(r.content);
      channels[c.id] = c;
    } else if (r.op == Op::Message) {
      auto m = decode_message(r.content);
      auto it = channels.find(m.channel_id);
      if (it == channels.end())
        throw FormatError(where(at) + ": Message on channel " + std::to_string(m.channel_id) + " before its Channel record");
      fn(it->second, m);
    }
  };
  std::size_t p = kMagic.size();
  RecordView rec{};
  while (p < end) {
    const std::size_t at = p;
    if (!next_record(data, p, rec)) throw FormatError(where(at) + ": record overruns the data section");
    if (rec.op == Op::DataEnd) break;
    if (rec.op == Op::Chunk) {
      const Bytes records = decompress_chunk(decode_chunk(rec.content), at);
      std::size_t cp = 0;
      RecordView inner{};
      while (cp < records.size()) {
        const std::size_t ip = cp;
        if (!next_record(records, cp, inner))
          throw FormatError(where(at) + ": record at chunk offset " + std::to_string(ip) + " overruns the chunk");
        handle(inner, at);
      }
    } else {
      handle(rec, at);
    }
  }
}

std::vector<Message> Reader::messages_by_index(std::uint16_t channel_id) const {
  std::vector<Message> out;
  for (const auto& ci : chunk_indexes_) {
    auto it = ci.message_index_offsets.find(channel_id);
    if (it == ci.message_index_offsets.end()) continue;
    std::size_t p = ci.chunk_start_offset;
    RecordView rec{};
    if (!next_record(file_, p, rec) || rec.op != Op::Chunk)
      throw FormatError(where(ci.chunk_start_offset) + ": ChunkIndex chunk_start_offset does not point at a Chunk");
    const Bytes records = decompress_chunk(decode_chunk(rec.content), ci.chunk_start_offset);
    p = it->second;
    if (!next_record(file_, p, rec) || rec.op != Op::MessageIndex)
      throw FormatError(where(it->second) + ": ChunkIndex message_index_offsets does not point at a MessageIndex");
    std::uint16_t ch = 0;
    for (const auto& [t, off] : decode_message_index(rec.content, ch)) {
      std::size_t mp = off;
      RecordView m{};
      if (!next_record(records, mp, m) || m.op != Op::Message)
        throw FormatError(where(it->second) + ": MessageIndex offset " + std::to_string(off) + " is not a Message");
      out.push_back(decode_message(m.content));
      (void)t;
    }
  }
  return out;
}

std::uint64_t Reader::chunk_message_count(const ChunkIndex& ci) const {
  std::uint64_t n = 0;
  for (const auto& [channel, off] : ci.message_index_offsets) {
    std::size_t p = off;
    RecordView rec{};
    if (!next_record(file_, p, rec) || rec.op != Op::MessageIndex)
      throw FormatError(where(off) + ": ChunkIndex message_index_offsets does not point at a MessageIndex");
    std::uint16_t ch = 0;
    n += decode_message_index(rec.content, ch).size();
  }
  return n;
}

VerifyReport Reader::verify() const {
  VerifyReport rep;
  const std::size_t footer_pos = file_.size() - kMagic.size() - kFooterRecord;
  const std::size_t end = footer_.summary_start ? footer_.summary_start : footer_pos;
  auto data = sub(file_, 0, end);

  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Channel> channels;
  Statistics found;
  bool any = false;
  struct FoundChunk {
    ChunkIndex ci;
    std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> index;  // from the chunk records
  };
  std::vector<FoundChunk> chunks;
  std::optional<std::uint64_t> data_end_at;

  auto count_message = [&](const Message& m, std::uint64_t at) {
    auto it = channels.find(m.channel_id);
    if (it == channels.end())
      throw FormatError(where(at) + ": Message on channel " + std::to_string(m.channel_id) + " before its Channel record");
    if (!any) found.message_start_time = found.message_end_time = m.log_time_ns;
    any = true;
    found.message_start_time = std::min(found.message_start_time, m.log_time_ns);
    found.message_end_time = std::max(found.message_end_time, m.log_time_ns);
    ++found.message_count;
    ++found.channel_message_counts[m.channel_id];
    ++rep.messages_per_topic[it->second.topic];
  };
  auto define = [&](const RecordView& r, std::uint64_t at) {
    if (r.op == Op::Schema) {
      auto s = decode_schema(r.content);
      if (s.id == 0) throw FormatError(where(at) + ": Schema id 0 is reserved");
      schemas[s.id] = s;
    } else if (r.op == Op::Channel) {
      auto c = decode_channel(r.content);
      if (c.schema_id != 0 && !schemas.count(c.schema_id))
        throw FormatError(where(at) + ": Channel \"" + c.topic + "\" refers to schema " + std::to_string(c.schema_id) +
                          " not defined before it");
      channels[c.id] = c;
    }
  };

  std::size_t p = kMagic.size();
  RecordView rec{};
  bool first = true;
  while (p < end) {
    const std::size_t at = p;
    if (!next_record(data, p, rec)) throw FormatError(where(at) + ": record overruns the data section");
    if (first && rec.op != Op::Header) throw FormatError(where(at) + ": first record is not a Header");
    first = false;
    if (rec.op == Op::DataEnd) {
      data_end_at = at;
      const std::uint32_t crc = decode_data_end(rec.content);
      if (crc != 0 && crc != crc32(sub(file_, 0, at))) throw FormatError(where(at) + ": DataEnd data_section_crc mismatch");
      if (p != end) throw FormatError(where(p) + ": bytes between DataEnd and the summary");
      break;
    }
    if (rec.op == Op::Chunk) {
      const ChunkHeader ch = decode_chunk(rec.content);
      const Bytes records = decompress_chunk(ch, at);
      FoundChunk fc;
      fc.ci.chunk_start_offset = at;
      fc.ci.chunk_length = p - at;
      fc.ci.compression = ch.compression;
      fc.ci.compressed_size = ch.records.size();
      fc.ci.uncompressed_size = ch.uncompressed_size;
      fc.ci.message_start_time = ch.message_start_time;
      fc.ci.message_end_time = ch.message_end_time;
      std::size_t cp = 0;
      RecordView inner{};
      std::uint64_t lo = UINT64_MAX, hi = 0;
      while (cp < records.size()) {
        const std::size_t ip = cp;
        if (!next_record(records, cp, inner))
          throw FormatError(where(at) + ": record at chunk offset " + std::to_string(ip) + " overruns the chunk");
        if (inner.op == Op::Message) {
          const Message m = decode_message(inner.content);
          count_message(m, at);
          fc.index[m.channel_id].emplace_back(m.log_time_ns, ip);
          lo = std::min(lo, m.log_time_ns);
          hi = std::max(hi, m.log_time_ns);
        } else {
          define(inner, at);
        }
      }
      if (!fc.index.empty() && (lo != ch.message_start_time || hi != ch.message_end_time))
        throw FormatError(where(at) + ": Chunk message_start_time/message_end_time do not bound its messages");
      // The MessageIndex records that follow the chunk.
      std::size_t ip = p;
      while (ip < end) {
        const std::size_t mat = ip;
        RecordView mi{};
        if (!next_record(data, ip, mi) || mi.op != Op::MessageIndex) break;
        std::uint16_t channel = 0;
        auto entries = decode_message_index(mi.content, channel);
        auto f = fc.index.find(channel);
        auto want = f == fc.index.end() ? decltype(entries){} : f->second;
        auto sorted = entries;
        std::sort(sorted.begin(), sorted.end());
        std::sort(want.begin(), want.end());
        if (sorted != want)
          throw FormatError(where(mat) + ": MessageIndex of channel " + std::to_string(channel) +
                            " does not list exactly the chunk's messages (log_time, offset)");
        fc.ci.message_index_offsets[channel] = mat;
        rep.message_index_entries += entries.size();
        p = ip;
      }
      fc.ci.message_index_length = p - (fc.ci.chunk_start_offset + fc.ci.chunk_length);
      for (const auto& [channel, e] : fc.index)
        if (!fc.ci.message_index_offsets.count(channel) && !chunk_indexes_.empty())
          throw FormatError(where(at) + ": Chunk has no MessageIndex for channel " + std::to_string(channel));
      chunks.push_back(std::move(fc));
      continue;
    }
    if (rec.op == Op::Message) {
      count_message(decode_message(rec.content), at);
      continue;
    }
    if (rec.op == Op::Footer) throw FormatError(where(at) + ": Footer inside the data section");
    define(rec, at);
  }
  if (!data_end_at && footer_.summary_start != 0) throw FormatError(name_ + ": no DataEnd record before the summary");
  rep.chunks = chunks.size();
  rep.messages = found.message_count;

  // Summary against what the data section holds.
  if (footer_.summary_start != 0) {
    if (chunk_indexes_.size() != chunks.size())
      throw FormatError(name_ + ": summary has " + std::to_string(chunk_indexes_.size()) + " ChunkIndex records, data has " +
                        std::to_string(chunks.size()) + " chunks");
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      const ChunkIndex& a = chunk_indexes_[i];
      const ChunkIndex& b = chunks[i].ci;
      const std::string w = where(b.chunk_start_offset) + ": ChunkIndex " + std::to_string(i) + ": ";
      if (a.chunk_start_offset != b.chunk_start_offset) throw FormatError(w + "chunk_start_offset mismatch");
      if (a.chunk_length != b.chunk_length) throw FormatError(w + "chunk_length mismatch");
      if (a.message_index_offsets != b.message_index_offsets) throw FormatError(w + "message_index_offsets mismatch");
      if (a.message_index_length != b.message_index_length) throw FormatError(w + "message_index_length mismatch");
      if (a.compression != b.compression) throw FormatError(w + "compression mismatch");
      if (a.compressed_size != b.compressed_size) throw FormatError(w + "compressed_size mismatch");
      if (a.uncompressed_size != b.uncompressed_size) throw FormatError(w + "uncompressed_size mismatch");
      if (a.message_start_time != b.message_start_time || a.message_end_time != b.message_end_time)
        throw FormatError(w + "message_start_time/message_end_time mismatch");
    }
    if (statistics_) {
      const Statistics& s = *statistics_;
      const std::string w = name_ + ": Statistics ";
      if (s.message_count != found.message_count)
        throw FormatError(w + "message_count " + std::to_string(s.message_count) + ", file holds " +
                          std::to_string(found.message_count));
      if (s.chunk_count != chunks.size()) throw FormatError(w + "chunk_count mismatch");
      if (s.schema_count != schemas.size()) throw FormatError(w + "schema_count mismatch");
      if (s.channel_count != channels.size()) throw FormatError(w + "channel_count mismatch");
      if (found.message_count && (s.message_start_time != found.message_start_time || s.message_end_time != found.message_end_time))
        throw FormatError(w + "message_start_time/message_end_time mismatch");
      if (s.channel_message_counts != found.channel_message_counts) throw FormatError(w + "channel_message_counts mismatch");
    }
    for (const auto& [id, s] : schemas_)
      if (!schemas.count(id) || schemas.at(id).data != s.data || schemas.at(id).name != s.name)
        throw FormatError(name_ + ": summary Schema " + std::to_string(id) + " differs from the data section");
    for (const auto& [id, c] : channels_)
      if (!channels.count(id) || channels.at(id).topic != c.topic || channels.at(id).schema_id != c.schema_id)
        throw FormatError(name_ + ": summary Channel " + std::to_string(id) + " differs from the data section");
    // Each SummaryOffset group holds only records of its opcode.
    for (const auto& g : summary_offsets_) {
      if (g.group_start < footer_.summary_start || g.group_start + g.group_length > footer_.summary_offset_start)
        throw FormatError(name_ + ": SummaryOffset group of opcode " + std::to_string(g.group_opcode) + " out of range");
      auto grp = sub(file_, 0, g.group_start + g.group_length);
      std::size_t q = g.group_start;
      while (q < g.group_start + g.group_length) {
        if (!next_record(grp, q, rec) || static_cast<std::uint8_t>(rec.op) != g.group_opcode)
          throw FormatError(where(q) + ": SummaryOffset group of opcode " + std::to_string(g.group_opcode) +
                            " holds another record");
      }
    }
  }
  return rep;
}

std::vector<Metadata> Reader::metadata(const std::string& name) const {
  std::vector<Metadata> out;
  for (const auto& mi : metadata_indexes_) {
    if (mi.name != name) continue;
    RecordView rec{};
    std::size_t q = mi.offset;
    if (mi.offset >= footer_.summary_start || !next_record(sub(file_, 0, footer_.summary_start), q, rec) ||
        rec.op != Op::Metadata || q - mi.offset != mi.length)
      throw FormatError(where(mi.offset) + ": MetadataIndex '" + name + "' does not point at its Metadata record");
    out.push_back(decode_metadata(rec.content));
  }
  return out;
}

}  // namespace despin::mcap
