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

}  // namespace
}  // namespace despin::console
