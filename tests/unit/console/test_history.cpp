#include <gtest/gtest.h>

#include "history.hpp"

namespace despin::console {
namespace {

HistorySample sample(std::uint64_t t_ns, std::size_t bytes) {
  return {t_ns, std::make_shared<const std::vector<std::uint8_t>>(bytes, static_cast<std::uint8_t>(t_ns))};
}
constexpr std::uint64_t kS = 1'000'000'000ull;

TEST(History, KeepsTheLastMaxAgePerChannelOldestFirst) {
  History h(std::chrono::seconds(10), 1u << 20);
  for (std::uint64_t t = 100; t <= 130; ++t) h.add(1, sample(t * kS, 8));
  const auto s = h.samples(1);
  ASSERT_EQ(s.size(), 11u);  // 120..130 s
  EXPECT_EQ(s.front().log_time_ns, 120 * kS);
  EXPECT_EQ(s.back().log_time_ns, 130 * kS);
  EXPECT_EQ(h.count(2), 0u);
  h.prune(135 * kS);
  EXPECT_EQ(h.count(1), 6u);
  h.prune(1000 * kS);
  EXPECT_EQ(h.count(1), 0u);
  EXPECT_EQ(h.bytes(), 0u);
}

TEST(History, TheByteBoundDropsTheOldestSampleOfAllChannels) {
  History h(std::chrono::seconds(1000), 100);
  h.add(1, sample(1 * kS, 40));
  h.add(2, sample(2 * kS, 40));
  h.add(1, sample(3 * kS, 40));  // 120 bytes > 100: channel 1's sample at 1 s goes
  EXPECT_EQ(h.bytes(), 80u);
  EXPECT_EQ(h.evicted(), 1u);
  ASSERT_EQ(h.samples(1).size(), 1u);
  EXPECT_EQ(h.samples(1)[0].log_time_ns, 3 * kS);
  EXPECT_EQ(h.samples(2).size(), 1u);
}

TEST(History, ZeroAgeTurnsItOff) {
  History h(std::chrono::seconds(0), 1000);
  h.add(1, sample(kS, 8));
  EXPECT_EQ(h.count(1), 0u);
}

TEST(History, ALatchedChannelKeepsItsNewestSampleWhateverTheBounds) {
  History h(std::chrono::seconds(10), 100);
  h.set_latched(7);
  h.add(7, sample(1 * kS, 60));  // the mesh, once
  h.add(7, sample(2 * kS, 30));  // a new scenario's mesh replaces it only by age or bytes
  for (std::uint64_t t = 3; t <= 40; ++t) h.add(1, sample(t * kS, 30));
  h.prune(1000 * kS);
  ASSERT_EQ(h.count(7), 1u);
  EXPECT_EQ(h.samples(7).front().log_time_ns, 2 * kS);
  EXPECT_EQ(h.count(1), 0u);
  History tiny(std::chrono::seconds(10), 40);  // a latched sample alone over the bound: kept, no endless eviction
  tiny.set_latched(7);
  tiny.add(7, sample(1 * kS, 30));
  tiny.add(1, sample(1 * kS, 30));
  EXPECT_EQ(tiny.count(7), 1u);
}

}  // namespace
}  // namespace despin::console
