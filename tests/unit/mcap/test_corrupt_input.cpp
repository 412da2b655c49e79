// Issue 14: a corrupt data section is refused by readers that analyse it (data CRC), recover
// marks what no CRC vouches for, and no chunk header's size claim is allocated on trust.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

#include "mcap/data_crc.hpp"
#include "mcap/reader.hpp"
#include "mcap/recover.hpp"
#include "test_support.hpp"

using namespace despin::mcap;
using mcaptest::write_file;

namespace {

RecoverReport recover_into_memory(std::span<const std::uint8_t> in, Bytes* out = nullptr) {
  auto sink = std::make_unique<MemorySink>();
  MemorySink* mem = sink.get();
  Writer w(std::move(sink));
  const RecoverReport rep = recover(in, w);
  w.close();
  if (out) *out = mem->bytes();
  return rep;
}

// Offset of the first occurrence of `text` in `b`.
std::size_t find(const Bytes& b, const std::string& text) {
  const auto it = std::search(b.begin(), b.end(), text.begin(), text.end());
  return static_cast<std::size_t>(it - b.begin());
}

void put_u64_at(Bytes& b, std::size_t at, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) b[at + k] = static_cast<std::uint8_t>(v >> (8 * k));
}

TEST(McapCorruptInput, IntactFileDataCrcMatches) {
  WriterOptions opt;
  opt.chunk_size_bytes = 3000;
  const Bytes f = write_file(200, opt);
  EXPECT_EQ(check_data_crc(f).state, DataCrcState::kMatch);
  EXPECT_NO_THROW(require_data_crc(f, "f.mcap"));
  Bytes out;
  const RecoverReport rep = recover_into_memory(f, &out);
  EXPECT_EQ(rep.data_crc, DataCrcState::kMatch);
  EXPECT_EQ(rep.unverified_records, 0u);
  EXPECT_TRUE(rep.complete());
  const Reader r(out);
  EXPECT_NO_THROW(r.verify());
  const auto marks = r.metadata(kRecoverMetadataName);
  ASSERT_EQ(marks.size(), 1u);
  EXPECT_EQ(marks[0].metadata.at("complete"), "true");
  EXPECT_EQ(marks[0].metadata.at("data_crc"), "match");
  EXPECT_EQ(marks[0].metadata.at("unverified_records"), "0");
  EXPECT_EQ(marks[0].metadata.at("unverified"), "");
  EXPECT_EQ(marks[0].metadata.at("messages"), "200");
}

TEST(McapCorruptInput, CorruptSchemaFailsTheDataCrcAndRecoverMarksIt) {
  WriterOptions opt;
  opt.chunk_size_bytes = 3000;
  Bytes f = write_file(200, opt);
  // Flip one byte of the first schema's IDL text: no chunk CRC covers the Schema records.
  const std::size_t at = find(f, "module despin");
  ASSERT_LT(at, f.size());
  f[at + 2] ^= 0x20;
  const DataCrcCheck c = check_data_crc(f);
  EXPECT_EQ(c.state, DataCrcState::kMismatch);
  try {
    require_data_crc(f, "f.mcap");
    ADD_FAILURE() << "corrupt data section accepted";
  } catch (const FormatError& e) {
    char expected[256];
    std::snprintf(expected, sizeof expected,
                  "f.mcap: DataEnd data_section_crc mismatch at offset %llu (recorded 0x%08x, "
                  "computed 0x%08x): the data section is corrupt; --ignore-crc reads it anyway "
                  "(forensics)",
                  static_cast<unsigned long long>(c.data_end_offset), c.recorded, c.computed);
    EXPECT_EQ(std::string(e.what()), expected);
  }
  // recover keeps what it can but says the result is not a verified copy.
  Bytes out;
  const RecoverReport rep = recover_into_memory(f, &out);
  EXPECT_TRUE(rep.reached_data_end);
  EXPECT_EQ(rep.data_crc, DataCrcState::kMismatch);
  EXPECT_EQ(rep.unverified_records, 4u);  // 2 schemas + 2 channels outside the chunks
  EXPECT_FALSE(rep.complete());
  // ... and the recovered file itself says which records those are.
  const Reader in(f), r(out);
  EXPECT_NO_THROW(r.verify());
  const auto marks = r.metadata(kRecoverMetadataName);
  ASSERT_EQ(marks.size(), 1u);
  const auto& kv = marks[0].metadata;
  std::string expected;
  for (const auto& [id, s] : in.schemas()) expected += "schema " + std::to_string(id) + " " + s.name + "\n";
  for (const auto& [id, c] : in.channels()) expected += "channel " + c.topic + "\n";
  EXPECT_EQ(kv.at("unverified"), expected);
  EXPECT_EQ(kv.at("unverified_records"), "4");
  EXPECT_EQ(kv.at("data_crc"), "mismatch");
  EXPECT_EQ(kv.at("complete"), "false");
  EXPECT_EQ(kv.at("chunks_dropped"), "0");
  EXPECT_EQ(kv.at("messages"), "200");
}

TEST(McapCorruptInput, HugeChunkSizeClaimIsNeverAllocated) {
  WriterOptions opt;
  opt.compression = Compression::Zstd;
  opt.chunk_size_bytes = 3000;
  const Bytes good = write_file(600, opt);
  const Reader r(good);
  ASSERT_GT(r.chunk_indexes().size(), 2u);
  const auto& ci = r.chunk_indexes()[1];
  // Chunk content: message_start_time, message_end_time, uncompressed_size (u64 each).
  const std::size_t size_at = ci.chunk_start_offset + kRecordPrefix + 16;
  Bytes f = good;
  put_u64_at(f, size_at, std::uint64_t{8} << 30);  // 8 GiB in a file of a few kB
  RecoverReport rep;
  ASSERT_NO_THROW(rep = recover_into_memory(f));
  EXPECT_EQ(rep.chunks_dropped, 1u);
  EXPECT_EQ(rep.chunks_kept, r.chunk_indexes().size() - 1);
  // The reader names the claim and why it is not believed.
  const std::size_t records = ci.compressed_size;
  try {
    Reader(f).verify();
    ADD_FAILURE() << "accepted";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  ": uncompressed_size 8589934592 for " + std::to_string(records) +
                  " compressed bytes is beyond zstd's 32768:1 ceiling (corrupt header)"),
              std::string::npos)
        << e.what();
  }
  // A claim within the ceiling but larger or smaller than the data: refused by what zstd
  // produced, with memory following the real output.
  Bytes g = good;
  put_u64_at(g, size_at, ci.uncompressed_size + 100000);
  EXPECT_EQ(recover_into_memory(g).chunks_dropped, 1u);
  Bytes h = good;
  put_u64_at(h, size_at, ci.uncompressed_size - 1);
  ChunkHeader ch = decode_chunk(std::span<const std::uint8_t>(h).subspan(
      ci.chunk_start_offset + kRecordPrefix, ci.chunk_length - kRecordPrefix));
  try {
    decompress_chunk(ch, ci.chunk_start_offset);
    ADD_FAILURE() << "accepted";
  } catch (const FormatError& e) {
    EXPECT_EQ(std::string(e.what()), "Chunk at offset " + std::to_string(ci.chunk_start_offset) +
                                         ": records decompress to more than uncompressed_size " +
                                         std::to_string(ci.uncompressed_size - 1));
  }
}

}  // namespace

// Found by fuzz/fuzz_mcap_reader: a MessageIndex entry whose offset lies past the end of its
// chunk made next_record() wrap around (SEGV); now it is a FormatError.
TEST(McapCorruptInput, IndexOffsetPastTheEndIsAFormatError) {
  Bytes pos_past_end(100, 0);
  std::size_t p = 1000;
  RecordView rec{};
  EXPECT_FALSE(next_record(pos_past_end, p, rec));
  EXPECT_EQ(p, 1000u);

  const Reader r = Reader::open(std::string(DESPIN_SOURCE_DIR) +
                                "/tests/data/mcap/message_index_offset_past_end.mcap");
  bool refused = false;
  for (const auto& [id, channel] : r.channels()) {
    try {
      (void)r.messages_by_index(id);
    } catch (const FormatError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string(DESPIN_SOURCE_DIR) + "/tests/data/mcap/message_index_offset_past_end.mcap: "
                "offset 819: MessageIndex offset 59766 is not a Message");
      refused = true;
    }
  }
  EXPECT_TRUE(refused);
}

// Found by fuzz/fuzz_mcap_recover: input channel ids were passed to the output writer, which
// assigns its own; a message on channel 0 then threw "message on unknown channel id 0" out
// of recover. The recovered file must always verify.
TEST(McapCorruptInput, RecoverMapsChannelIdsAndNeverThrows) {
  std::ifstream in(std::string(DESPIN_SOURCE_DIR) + "/tests/data/mcap/recover_channel_id_zero.mcap",
                   std::ios::binary);
  const Bytes f((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(f.empty());
  Bytes out;
  RecoverReport rep;
  ASSERT_NO_THROW(rep = recover_into_memory(f, &out));
  const Reader r(out);
  EXPECT_EQ(r.verify().messages, rep.messages);
}
