// The response grid's on-disk cache: exact round trip, stale keys refused, damaged files
// reported (never loaded), writes atomic.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "forecast/response_cache.hpp"

using namespace despin;
using namespace despin::forecast;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path dir = fs::temp_directory_path() / ("despin-cache-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(dir); }
  ~TempDir() { fs::remove_all(dir); }
  std::string file(const std::string& name) const { return (dir / name).string(); }
};

ResponseGrid sample_grid() {
  ResponseGrid g({6, 2, -0.1, 0.3});
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 2; ++j) {
      PulseResponse& r = g.node(i, j);
      r.delta_L_B_kgm2_s = Vec3(1e-6 * i, -2e-7 * j, 3.3e-6 / (i + 1));
      r.delta_p_B_Ns = Vec3(0.1 / 3 * i, 1e-300, -j);
      r.energy_on_target_J = 0.4 - 0.01 * i;
      r.energy_restricted_J = 1e-3 * j;
      r.fired = (i + j) % 3 == 0 ? 0.0 : 1.0;
    }
  }
  return g;
}

const CacheKey kKey{"0123456789abcdef", "issue13-test-1"};

}  // namespace

TEST(ResponseCache, RoundTripIsExact) {
  TempDir t;
  const ResponseGrid g = sample_grid();
  write_response_cache(t.file("grid.bin"), kKey, g);
  const CacheRead r = read_response_cache(t.file("grid.bin"), kKey);
  ASSERT_EQ(r.status, CacheStatus::kLoaded) << r.message;
  EXPECT_EQ(r.grid->spec().azimuth_nodes, 6);
  EXPECT_EQ(r.grid->spec().elevation_max_rad, 0.3);
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 2; ++j) {
      EXPECT_EQ(r.grid->node(i, j).delta_L_B_kgm2_s, g.node(i, j).delta_L_B_kgm2_s);
      EXPECT_EQ(r.grid->node(i, j).delta_p_B_Ns, g.node(i, j).delta_p_B_Ns);
      EXPECT_EQ(r.grid->node(i, j).energy_on_target_J, g.node(i, j).energy_on_target_J);
      EXPECT_EQ(r.grid->node(i, j).fired, g.node(i, j).fired);
    }
  }
  // Nothing but the cache file is left behind (the temporary was renamed).
  EXPECT_EQ(std::distance(fs::directory_iterator(t.dir), fs::directory_iterator{}), 1);
}

TEST(ResponseCache, AnotherScenarioOrCodeVersionIsStale) {
  TempDir t;
  write_response_cache(t.file("grid.bin"), kKey, sample_grid());
  const CacheRead a = read_response_cache(t.file("grid.bin"), {"fedcba9876543210", kKey.code_version});
  EXPECT_EQ(a.status, CacheStatus::kStale);
  EXPECT_FALSE(a.grid.has_value());
  EXPECT_NE(a.message.find("built for scenario 0123456789abcdef"), std::string::npos) << a.message;
  const CacheRead b = read_response_cache(t.file("grid.bin"), {kKey.scenario_hash, "issue13-test-2"});
  EXPECT_EQ(b.status, CacheStatus::kStale);
  EXPECT_NE(b.message.find("code issue13-test-1"), std::string::npos) << b.message;
}

TEST(ResponseCache, MissingDamagedAndTruncatedFilesAreNamedNeverLoaded) {
  TempDir t;
  EXPECT_EQ(read_response_cache(t.file("none.bin"), kKey).status, CacheStatus::kMissing);
  const std::string path = t.file("grid.bin");
  write_response_cache(path, kKey, sample_grid());
  std::string bytes;
  {
    std::ifstream f(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(f), {});
  }
  auto write = [&](const std::string& s) { std::ofstream(path, std::ios::binary | std::ios::trunc) << s; };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;  // one bit inside the payload
  write(flipped);
  CacheRead r = read_response_cache(path, kKey);
  EXPECT_EQ(r.status, CacheStatus::kCorrupt);
  EXPECT_NE(r.message.find(path), std::string::npos);
  EXPECT_NE(r.message.find("checksum mismatch"), std::string::npos) << r.message;
  write(bytes.substr(0, bytes.size() - 40));
  r = read_response_cache(path, kKey);
  EXPECT_EQ(r.status, CacheStatus::kCorrupt);
  EXPECT_NE(r.message.find("truncated"), std::string::npos) << r.message;
  write("");
  EXPECT_EQ(read_response_cache(path, kKey).status, CacheStatus::kCorrupt);
}

TEST(ResponseCache, UnwritablePathAndBadKeysAreRefused) {
  EXPECT_THROW(write_response_cache("/nonexistent-dir/grid.bin", kKey, sample_grid()), std::runtime_error);
  EXPECT_THROW(write_response_cache("/tmp/x.bin", {"has space", "v"}, sample_grid()), std::invalid_argument);
  EXPECT_THROW(write_response_cache("/tmp/x.bin", {"h", ""}, sample_grid()), std::invalid_argument);
}
