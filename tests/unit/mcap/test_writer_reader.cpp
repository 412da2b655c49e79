// Writer output read back by the verifying reader: every message, byte for byte, through
// the linear path and the index path; file structure per the MCAP specification.
#include <gtest/gtest.h>

#include "mcap/reader.hpp"
#include "test_support.hpp"

using namespace despin::mcap;
using mcaptest::payload;
using mcaptest::write_file;

namespace {
std::uint64_t le64(const Bytes& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t{b[at + i]} << (8 * i);
  return v;
}

class WriterReader : public ::testing::TestWithParam<Compression> {};
}  // namespace

TEST_P(WriterReader, EveryMessageComesBackByteForByte) {
  WriterOptions opt;
  opt.compression = GetParam();
  opt.chunk_size_bytes = 4096;   // several chunks
  std::uint16_t ch[2];
  const std::uint32_t n = 1000;
  const Bytes file = write_file(n, opt, ch);
  Reader r(file);
  const VerifyReport rep = r.verify();
  EXPECT_EQ(rep.messages, n);
  EXPECT_EQ(rep.message_index_entries, n);
  EXPECT_GT(rep.chunks, 10u);
  EXPECT_EQ(rep.messages_per_topic.at("despin_TwinState"), n / 2);
  EXPECT_EQ(rep.messages_per_topic.at("despin_PulseResult"), n / 2);
  ASSERT_TRUE(r.statistics());
  EXPECT_EQ(r.statistics()->message_count, n);
  EXPECT_EQ(r.statistics()->message_start_time, 1'000'000'000ull);
  EXPECT_EQ(r.statistics()->message_end_time, 1'000'000'000ull + (n - 1) * 1000ull);
  EXPECT_EQ(r.statistics()->chunk_count, rep.chunks);
  EXPECT_EQ(r.chunk_indexes().size(), rep.chunks);
  for (const auto& ci : r.chunk_indexes()) EXPECT_EQ(ci.compression, compression_name(GetParam()));
  ASSERT_EQ(r.schemas().size(), 2u);
  EXPECT_EQ(r.schemas().begin()->second.name, "despin::TwinState");
  EXPECT_EQ(r.schemas().begin()->second.encoding, "omgidl");
  EXPECT_NE(r.schemas().begin()->second.data.find("struct TwinState"), std::string::npos);
  EXPECT_EQ(r.channels().at(ch[0]).message_encoding, "cdr");

  std::uint32_t i = 0;
  r.for_each_message([&](const Channel& c, const Message& m) {
    const std::uint16_t want = (i % 2) ? ch[1] : ch[0];
    ASSERT_EQ(c.id, want);
    ASSERT_EQ(m.sequence, i / 2);
    ASSERT_EQ(m.log_time_ns, 1'000'000'000ull + i * 1000ull);
    ASSERT_EQ(m.publish_time_ns, 999'000'000ull + i * 1000ull);
    ASSERT_EQ(m.data, payload(want, i, 40 + i % 50));
    ++i;
  });
  EXPECT_EQ(i, n);
  const auto by_index = r.messages_by_index(ch[1]);
  ASSERT_EQ(by_index.size(), n / 2);
  for (std::uint32_t k = 0; k < n / 2; ++k) EXPECT_EQ(by_index[k].data, payload(ch[1], 2 * k + 1, 40 + (2 * k + 1) % 50));
}

INSTANTIATE_TEST_SUITE_P(Compression, WriterReader, ::testing::Values(Compression::None, Compression::Zstd));

TEST(McapWriter, FileFramesAndFooterOffsetsFollowTheSpecification) {
  WriterOptions opt;
  opt.compression = Compression::None;
  opt.chunk_size_bytes = 2000;
  const Bytes f = write_file(100, opt);
  ASSERT_GT(f.size(), 100u);
  EXPECT_TRUE(std::equal(kMagic.begin(), kMagic.end(), f.begin()));
  EXPECT_TRUE(std::equal(kMagic.begin(), kMagic.end(), f.end() - 8));
  EXPECT_EQ(f[8], static_cast<std::uint8_t>(Op::Header));
  const std::size_t footer = f.size() - 8 - 29;
  EXPECT_EQ(f[footer], static_cast<std::uint8_t>(Op::Footer));
  EXPECT_EQ(le64(f, footer + 1), 20u);
  const std::uint64_t summary_start = le64(f, footer + 9);
  const std::uint64_t offsets_start = le64(f, footer + 17);
  // DataEnd (13 bytes) immediately precedes the summary, whose first record is a Schema.
  EXPECT_EQ(f[summary_start - 13], static_cast<std::uint8_t>(Op::DataEnd));
  EXPECT_EQ(f[summary_start], static_cast<std::uint8_t>(Op::Schema));
  EXPECT_EQ(f[offsets_start], static_cast<std::uint8_t>(Op::SummaryOffset));
  // DataEnd CRC covers every byte before the DataEnd record, magic included.
  std::uint32_t stored = 0;
  for (int i = 0; i < 4; ++i) stored |= std::uint32_t{f[summary_start - 4 + i]} << (8 * i);
  EXPECT_EQ(stored, crc32(std::span(f).first(summary_start - 13)));
  // Summary CRC covers the summary up to (not including) the summary_crc field.
  std::uint32_t scrc = 0;
  for (int i = 0; i < 4; ++i) scrc |= std::uint32_t{f[footer + 25 + i]} << (8 * i);
  EXPECT_EQ(scrc, crc32(std::span(f).subspan(summary_start, footer + 25 - summary_start)));
  Reader r(f);
  // Four groups: Schema, Channel, Statistics, ChunkIndex.
  ASSERT_EQ(r.summary_offsets().size(), 4u);
  EXPECT_EQ(r.summary_offsets()[0].group_opcode, 0x03);
  EXPECT_EQ(r.summary_offsets()[0].group_start, summary_start);
  EXPECT_EQ(r.summary_offsets()[3].group_opcode, 0x08);
  EXPECT_EQ(r.summary_offsets()[3].group_start + r.summary_offsets()[3].group_length, offsets_start);
}

TEST(McapWriter, ZstdChunksOfRepeatedMessagesShrinkTenfold) {
  // A chunk of identical 1 kB messages is one message plus back-references for LZ77.
  auto sink = std::make_unique<MemorySink>();
  MemorySink* mem = sink.get();
  WriterOptions opt;
  opt.chunk_size_bytes = 64 * 1024;
  Writer w(std::move(sink), opt);
  const auto c = w.add_channel(despin_channel("MeritMap", w.add_schema(despin_schema("MeritMap"))));
  const Bytes p(1000, 0x5A);
  for (std::uint32_t i = 0; i < 200; ++i) w.write(MessageRef{c, i, 5, 5, p});
  w.close();
  Reader r(mem->bytes());
  EXPECT_EQ(r.verify().messages, 200u);
  ASSERT_GE(r.chunk_indexes().size(), 3u);
  for (const auto& ci : r.chunk_indexes()) {
    EXPECT_EQ(ci.compression, "zstd");
    EXPECT_LT(ci.compressed_size * 10, ci.uncompressed_size);
  }
}

TEST(McapWriter, EmptyRecordingIsValid) {
  Bytes f = write_file(0, WriterOptions{});
  Reader r(f);
  EXPECT_EQ(r.verify().messages, 0u);
  EXPECT_EQ(r.statistics()->chunk_count, 0u);
}

TEST(McapWriter, RejectsUnknownChannelAndDuplicateIds) {
  Writer w(std::make_unique<NullSink>());
  const Bytes p = payload(0, 0);
  EXPECT_THROW(w.write(MessageRef{3, 0, 0, 0, p}), std::invalid_argument);
  const auto s = w.add_schema(despin_schema("AimCommand"));
  EXPECT_THROW(w.add_schema(Schema{s, "x", "omgidl", ""}), std::invalid_argument);
  EXPECT_THROW(w.add_channel(Channel{0, 42, "t", "cdr", {}}), std::invalid_argument);
  EXPECT_THROW(despin_schema("NoSuchType"), std::invalid_argument);
}

TEST(McapReader, DetectsCorruptionWithPreciseErrors) {
  WriterOptions opt;
  opt.compression = Compression::None;
  opt.chunk_size_bytes = 2000;
  const Bytes good = write_file(100, opt);
  Reader ok(good);
  const auto& ci = ok.chunk_indexes().at(1);
  auto expect_error = [](const Bytes& f, const std::string& needle, bool at_open) {
    try {
      Reader r(f, "f.mcap");
      if (at_open) FAIL() << "opened despite " << needle;
      r.verify();
      FAIL() << "verified despite " << needle;
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  Bytes f = good;
  f[ci.chunk_start_offset + ci.chunk_length - 3] ^= 0x40;   // a payload byte of chunk 1
  expect_error(f, "uncompressed_crc mismatch", false);
  f = good;
  f[f.size() - 8 - 29 - 40] ^= 0x01;   // inside the summary
  expect_error(f, "summary_crc mismatch", true);
  f = good;
  f.resize(f.size() - 5);
  expect_error(f, "trailing magic missing", true);
  f = good;
  f[ci.message_index_offsets.begin()->second + 9 + 2 + 4 + 8] ^= 0x01;   // an offset in a MessageIndex
  expect_error(f, "MessageIndex of channel", false);
}
