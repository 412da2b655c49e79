// Record layouts and CRC of the MCAP specification, checked byte by byte.
#include <gtest/gtest.h>

#include "mcap/records.hpp"

using namespace despin::mcap;

namespace {
std::uint64_t le64(const Bytes& b, std::size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= std::uint64_t{b[at + i]} << (8 * i);
  return v;
}
}  // namespace

TEST(McapRecords, MagicIsTheSpecifiedEightBytes) {
  const std::string want("\x89MCAP0\r\n", 8);
  EXPECT_EQ(std::string(kMagic.begin(), kMagic.end()), want);
}

TEST(McapRecords, Crc32MatchesTheStandardCheckValue) {
  // CRC-32/ISO-HDLC check value of "123456789" is 0xCBF43926.
  const std::string s = "123456789";
  EXPECT_EQ(crc32(std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size())), 0xCBF43926u);
  // Continuing a CRC over two halves equals the CRC of the whole.
  auto whole = std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  EXPECT_EQ(crc32(whole.subspan(4), crc32(whole.first(4))), 0xCBF43926u);
}

TEST(McapRecords, MessageLayoutIsOpcodeLengthChannelSequenceTimesData) {
  Bytes b;
  const Bytes payload = {0x00, 0x01, 0x00, 0x00, 0xAA};
  encode_message(b, 0x0203, 0x04050607, 0x1112131415161718ull, 0x2122232425262728ull, payload);
  ASSERT_EQ(b.size(), 1 + 8 + 2 + 4 + 8 + 8 + payload.size());
  EXPECT_EQ(b[0], 0x05);
  EXPECT_EQ(le64(b, 1), 2 + 4 + 8 + 8 + payload.size());
  EXPECT_EQ(b[9], 0x03);   // channel id little endian
  EXPECT_EQ(b[10], 0x02);
  EXPECT_EQ(b[11], 0x07);  // sequence
  EXPECT_EQ(le64(b, 15), 0x1112131415161718ull);
  EXPECT_EQ(le64(b, 23), 0x2122232425262728ull);
  EXPECT_EQ(Bytes(b.begin() + 31, b.end()), payload);   // data: no length prefix
  const Message m = decode_message(std::span(b).subspan(9));
  EXPECT_EQ(m.channel_id, 0x0203);
  EXPECT_EQ(m.sequence, 0x04050607u);
  EXPECT_EQ(m.data, payload);
}

TEST(McapRecords, SchemaStringsAreU32LengthPrefixed) {
  Bytes b;
  encode(b, Schema{7, "a::B", "omgidl", "xyz"});
  // opcode, len, id u16, (u32 4)"a::B", (u32 6)"omgidl", (u32 3)"xyz"
  ASSERT_EQ(b.size(), 9u + 2 + 4 + 4 + 4 + 6 + 4 + 3);
  EXPECT_EQ(b[0], 0x03);
  EXPECT_EQ(le64(b, 1), b.size() - 9);
  EXPECT_EQ(b[11], 4);
  EXPECT_EQ(std::string(b.begin() + 15, b.begin() + 19), "a::B");
  const Schema s = decode_schema(std::span(b).subspan(9));
  EXPECT_EQ(s.id, 7);
  EXPECT_EQ(s.name, "a::B");
  EXPECT_EQ(s.encoding, "omgidl");
  EXPECT_EQ(s.data, "xyz");
}

TEST(McapRecords, ChannelMetadataMapCarriesItsByteLength) {
  Bytes b;
  encode(b, Channel{1, 2, "t", "cdr", {{"k", "vv"}}});
  // after id, schema id, "t", "cdr": map length u32 = (4+1)+(4+2) = 11
  const std::size_t map_at = 9 + 2 + 2 + 4 + 1 + 4 + 3;
  EXPECT_EQ(b[map_at], 11);
  const Channel c = decode_channel(std::span(b).subspan(9));
  EXPECT_EQ(c.metadata.at("k"), "vv");
  EXPECT_EQ(c.topic, "t");
}

TEST(McapRecords, ChunkIndexAndStatisticsRoundTrip) {
  ChunkIndex ci{1, 2, 3, 4, {{1, 100}, {5, 200}}, 60, "zstd", 7, 8};
  Bytes b;
  encode(b, ci);
  EXPECT_EQ(b[0], 0x08);
  const ChunkIndex d = decode_chunk_index(std::span(b).subspan(9));
  EXPECT_EQ(d.message_index_offsets, ci.message_index_offsets);
  EXPECT_EQ(d.compression, "zstd");
  EXPECT_EQ(d.uncompressed_size, 8u);
  // map byte length = 2 entries of (u16 + u64)
  EXPECT_EQ(b[9 + 32], 20);

  Statistics s;
  s.message_count = 9;
  s.schema_count = 1;
  s.channel_count = 2;
  s.chunk_count = 3;
  s.channel_message_counts = {{0, 4}, {1, 5}};
  b.clear();
  encode(b, s);
  EXPECT_EQ(b[0], 0x0B);
  EXPECT_EQ(le64(b, 1), 8u + 2 + 4 + 4 + 4 + 4 + 8 + 8 + 4 + 20);
  EXPECT_EQ(decode_statistics(std::span(b).subspan(9)).channel_message_counts, s.channel_message_counts);
}

TEST(McapRecords, TruncatedInputIsAFormatErrorNamingTheField) {
  Bytes b;
  encode(b, Schema{7, "a::B", "omgidl", "xyz"});
  auto cut = std::span(b).subspan(9, b.size() - 9 - 2);
  try {
    decode_schema(cut);
    FAIL() << "no error";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("Schema: field data"), std::string::npos) << e.what();
  }
  std::size_t pos = 0;
  RecordView r{};
  EXPECT_FALSE(next_record(std::span(b).first(b.size() - 1), pos, r));
  EXPECT_EQ(pos, 0u);
}
