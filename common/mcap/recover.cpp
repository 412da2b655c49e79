#include "mcap/recover.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include "mcap/reader.hpp"

namespace despin::mcap {

namespace {

// The list of unverified records stops growing here (the count stays exact).
constexpr std::size_t kMaxUnverifiedListBytes = 1 << 20;
}  // namespace

Metadata recover_metadata(const RecoverReport& rep, const std::string& unverified) {
  Metadata m{kRecoverMetadataName, {}};
  auto& kv = m.metadata;
  kv["input_bytes"] = std::to_string(rep.input_bytes);
  kv["bytes_used"] = std::to_string(rep.bytes_used);
  kv["chunks_kept"] = std::to_string(rep.chunks_kept);
  kv["chunks_dropped"] = std::to_string(rep.chunks_dropped);
  kv["messages"] = std::to_string(rep.messages);
  kv["messages_orphaned"] = std::to_string(rep.messages_orphaned);
  kv["stop_reason"] = rep.stop_reason;
  kv["data_crc"] = to_string(rep.data_crc);
  kv["unverified_records"] = std::to_string(rep.unverified_records);
  kv["unverified"] = unverified;
  kv["complete"] = rep.complete() ? "true" : "false";
  return m;
}

RecoverReport recover(std::span<const std::uint8_t> in, MessageSink& out) {
  RecoverReport rep;
  rep.input_bytes = in.size();
  if (in.size() < kMagic.size() || !std::equal(kMagic.begin(), kMagic.end(), in.begin()))
    throw FormatError("recover: input does not start with the MCAP magic");
  std::set<std::uint16_t> schemas;
  // Input channel id → the id the output writer gave it. The writer assigns every id itself,
  // so input ids (0, or one reused after an auto-assigned one) can never collide there
  // (found by fuzzing: a message on channel 0 threw out of recover).
  std::map<std::uint16_t, std::uint16_t> channels;
  std::uint64_t kept_without_crc = 0;  // records no chunk CRC covers
  std::string without_crc;              // ... one line each, as written into the output
  bool in_verified_chunk = false;
  auto note = [&](const std::string& line) {
    if (in_verified_chunk) return;
    ++kept_without_crc;
    if (without_crc.size() < kMaxUnverifiedListBytes) without_crc += line + "\n";
  };
  std::map<std::uint16_t, std::string> topics;  // input channel id → topic
  auto handle = [&](const RecordView& r) {
    switch (r.op) {
      case Op::Schema: {
        auto s = decode_schema(r.content);
        note("schema " + std::to_string(s.id) + " " + s.name);
        if (s.id != 0 && schemas.insert(s.id).second) out.add_schema(s);
        break;
      }
      case Op::Channel: {
        auto c = decode_channel(r.content);
        note("channel " + c.topic);
        topics.try_emplace(c.id, c.topic);
        if (c.schema_id != 0 && !schemas.count(c.schema_id)) c.schema_id = 0;
        if (!channels.count(c.id)) {
          const std::uint16_t input_id = c.id;
          c.id = 0;
          channels[input_id] = out.add_channel(c);
        }
        break;
      }
      case Op::Message: {
        auto m = decode_message(r.content);
        const auto ch = channels.find(m.channel_id);
        if (ch == channels.end()) {
          ++rep.messages_orphaned;
          break;
        }
        note("message " + topics[m.channel_id] + " sequence " + std::to_string(m.sequence) +
             " log_time_ns " + std::to_string(m.log_time_ns));
        out.write(MessageRef{ch->second, m.sequence, m.log_time_ns, m.publish_time_ns, m.data});
        ++rep.messages;
        break;
      }
      default: break;
    }
  };

  std::size_t p = kMagic.size();
  rep.bytes_used = p;
  RecordView rec{};
  while (true) {
    const std::size_t at = p;
    if (!next_record(in, p, rec)) {
      rep.stop_reason = at == in.size() ? "end of input" : "record at offset " + std::to_string(at) + " runs past the end";
      break;
    }
    if (rec.op == Op::DataEnd || rec.op == Op::Footer) {
      rep.reached_data_end = rec.op == Op::DataEnd;
      if (rep.reached_data_end) rep.data_crc = check_data_crc(in.subspan(0, p)).state;
      rep.stop_reason = std::string(op_name(rec.op)) + " at offset " + std::to_string(at);
      rep.bytes_used = p;
      break;
    }
    try {
      if (rec.op == Op::Chunk) {
        const ChunkHeader chunk = decode_chunk(rec.content);
        const Bytes records = decompress_chunk(chunk, at);
        in_verified_chunk = chunk.uncompressed_crc != 0;
        // Decode the whole chunk first so a damaged one contributes nothing.
        std::vector<RecordView> inner;
        std::size_t cp = 0;
        RecordView r{};
        while (cp < records.size()) {
          if (!next_record(records, cp, r)) throw FormatError("record overruns the chunk");
          inner.push_back(r);
        }
        for (const auto& x : inner) handle(x);
        ++rep.chunks_kept;
      } else {
        handle(rec);
      }
    } catch (const FormatError&) {
      if (rec.op == Op::Chunk) ++rep.chunks_dropped;
    }
    in_verified_chunk = false;
    rep.bytes_used = p;
  }
  rep.unverified_records = rep.data_crc == DataCrcState::kMatch ? 0 : kept_without_crc;
  out.add_metadata(recover_metadata(rep, rep.unverified_records ? without_crc : ""));
  return rep;
}

RecoverReport recover_file(const std::string& in_path, const std::string& out_path, WriterOptions options) {
  std::ifstream f(in_path, std::ios::binary);
  if (!f) throw std::runtime_error(in_path + ": cannot open");
  const Bytes in((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  if (in.size() >= kMagic.size() + kRecordPrefix && in[kMagic.size()] == static_cast<std::uint8_t>(Op::Header)) {
    Cursor c(std::span<const std::uint8_t>(in).subspan(kMagic.size() + kRecordPrefix), "Header");
    try {
      options.profile = c.string("profile");
    } catch (const FormatError&) {
    }
  }
  Writer w(out_path, options);
  RecoverReport rep = recover(in, w);
  w.close();
  return rep;
}

}  // namespace despin::mcap
