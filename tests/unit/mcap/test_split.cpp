// Splitting by size and by duration: every part is a complete file, nothing is lost.
#include <gtest/gtest.h>

#include <filesystem>

#include "mcap/reader.hpp"
#include "mcap/split_writer.hpp"
#include "test_support.hpp"

using namespace despin::mcap;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("despin_mcap_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::uint64_t write_parts(SplittingWriter& w, std::uint32_t n, std::uint64_t dt_ns) {
  const auto s = w.add_schema(despin_schema("TwinState"));
  const auto c = w.add_channel(despin_channel("TwinState", s));
  for (std::uint32_t i = 0; i < n; ++i) {
    const Bytes p = mcaptest::payload(c, i, 200);
    w.write(MessageRef{c, i, i * dt_ns, i * dt_ns, p});
  }
  w.close();
  return n;
}
}  // namespace

TEST(McapSplit, BySizeKeepsEveryPartBelowTheLimitAndEveryMessage) {
  const fs::path d = temp_dir("size");
  WriterOptions wo;
  wo.compression = Compression::None;
  wo.chunk_size_bytes = 4096;
  SplittingWriter w((d / "run.mcap").string(), wo, SplitOptions{64 * 1024, 0});
  write_parts(w, 2000, 1000);   // 2000 x ~231 B records = ~460 kB
  ASSERT_GE(w.files().size(), 7u);
  EXPECT_EQ(fs::path(w.files()[1]).filename(), "run_001.mcap");
  std::uint64_t total = 0;
  for (const auto& f : w.files()) {
    Reader r = Reader::open(f);
    total += r.verify().messages;
    // The writer's size estimate is an upper bound: the limit holds for the whole file,
    // and the split is not premature (the next message would not have fitted).
    EXPECT_LE(fs::file_size(f), 64u * 1024) << f;
    if (f != w.files().back()) {
      EXPECT_GT(fs::file_size(f), 64u * 1024 * 8 / 10) << f;
    }
  }
  EXPECT_EQ(total, 2000u);
  fs::remove_all(d);
}

TEST(McapSplit, ByDurationStartsANewFileEveryPeriod) {
  const fs::path d = temp_dir("duration");
  SplittingWriter w((d / "run.mcap").string(), WriterOptions{}, SplitOptions{0, 1'000'000'000ull});
  write_parts(w, 1000, 10'000'000ull);   // 10 s of log time at 100 Hz
  ASSERT_EQ(w.files().size(), 10u);
  for (const auto& f : w.files()) {
    Reader r = Reader::open(f);
    EXPECT_EQ(r.verify().messages, 100u) << f;
    EXPECT_EQ(r.statistics()->message_end_time - r.statistics()->message_start_time, 990'000'000ull);
  }
  fs::remove_all(d);
}
