// Recovery of truncated recordings: every complete chunk survives, nothing crashes.
#include <gtest/gtest.h>

#include "mcap/reader.hpp"
#include "mcap/recover.hpp"
#include "test_support.hpp"

using namespace despin::mcap;
using mcaptest::write_file;

namespace {
Bytes recover_bytes(std::span<const std::uint8_t> in, RecoverReport& rep) {
  auto sink = std::make_unique<MemorySink>();
  MemorySink* mem = sink.get();
  Writer w(std::move(sink));
  rep = recover(in, w);
  w.close();
  return mem->bytes();
}
}  // namespace

TEST(McapRecover, IntactFileRecoversEverything) {
  WriterOptions opt;
  opt.chunk_size_bytes = 3000;
  const Bytes f = write_file(500, opt);
  RecoverReport rep;
  Reader r(recover_bytes(f, rep));
  EXPECT_TRUE(rep.reached_data_end);
  EXPECT_EQ(rep.messages, 500u);
  EXPECT_EQ(rep.chunks_dropped, 0u);
  EXPECT_EQ(r.verify().messages, 500u);
}

TEST(McapRecover, TruncationKeepsExactlyTheCompleteChunks) {
  WriterOptions opt;
  opt.compression = Compression::Zstd;
  opt.chunk_size_bytes = 3000;
  const Bytes f = write_file(600, opt);
  const Reader full(f);
  const auto& chunks = full.chunk_indexes();
  ASSERT_GT(chunks.size(), 8u);
  // Messages in the chunks that end at or before a cut (from the chunk indexes).
  auto messages_before = [&](std::size_t cut) {
    std::uint64_t n = 0;
    for (const auto& ci : chunks) {
      if (ci.chunk_start_offset + ci.chunk_length > cut) break;
      n += full.chunk_message_count(ci);
    }
    return n;
  };
  // Cuts: inside the header, just after the channels, in every chunk, on chunk
  // boundaries, inside message indexes, inside the summary, one byte short.
  std::vector<std::size_t> cuts = {9, 30, chunks[0].chunk_start_offset, f.size() - 1, f.size() - 40};
  for (const auto& ci : chunks) {
    cuts.push_back(ci.chunk_start_offset + ci.chunk_length / 2);
    cuts.push_back(ci.chunk_start_offset + ci.chunk_length);
    cuts.push_back(ci.chunk_start_offset + ci.chunk_length - 1);
    cuts.push_back(ci.chunk_start_offset + ci.chunk_length + ci.message_index_length);
  }
  for (std::size_t cut : cuts) {
    SCOPED_TRACE("cut at " + std::to_string(cut));
    RecoverReport rep;
    const Bytes out = recover_bytes(std::span(f).first(cut), rep);
    Reader r(out);
    const VerifyReport v = r.verify();
    const std::uint64_t want = cut >= f.size() - 40 ? 600 : messages_before(cut);
    EXPECT_EQ(v.messages, want);
    EXPECT_EQ(rep.messages, want);
    EXPECT_EQ(rep.chunks_dropped, 0u);
    // Surviving messages are the leading ones, byte for byte.
    std::vector<Message> kept;
    r.for_each_message([&](const Channel&, const Message& m) { kept.push_back(m); });
    std::vector<Message> orig;
    full.for_each_message([&](const Channel&, const Message& m) { if (orig.size() < want) orig.push_back(m); });
    ASSERT_EQ(kept.size(), orig.size());
    for (std::size_t k = 0; k < kept.size(); ++k) {
      ASSERT_EQ(kept[k].data, orig[k].data);
      ASSERT_EQ(kept[k].log_time_ns, orig[k].log_time_ns);
    }
  }
}

TEST(McapRecover, CorruptChunkIsDroppedAndLaterChunksKept) {
  WriterOptions opt;
  opt.compression = Compression::None;
  opt.chunk_size_bytes = 3000;
  Bytes f = write_file(400, opt);
  const Reader full(f);
  const auto ci = full.chunk_indexes().at(2);
  const std::uint64_t lost = full.chunk_message_count(ci);
  f[ci.chunk_start_offset + ci.chunk_length - 2] ^= 0xFF;
  RecoverReport rep;
  Reader r(recover_bytes(f, rep));
  EXPECT_EQ(rep.chunks_dropped, 1u);
  EXPECT_EQ(r.verify().messages, 400u - lost);
}

TEST(McapRecover, NotAnMcapFileIsRefused) {
  const Bytes junk = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  RecoverReport rep;
  EXPECT_THROW(recover_bytes(junk, rep), FormatError);
}
