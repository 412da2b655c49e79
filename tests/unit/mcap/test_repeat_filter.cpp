// RepeatFilter (common/cyclone/repeat_filter.hpp): a sample delivered a second time is
// recognised by its writer, source timestamp and bytes, within the window of one topic.
#include <gtest/gtest.h>

#include <string>

#include "cyclone/repeat_filter.hpp"

using despin::ground::RepeatFilter;

TEST(RepeatFilter, TheSameSampleDeliveredAgainIsARepeat) {
  RepeatFilter f(8);
  EXPECT_FALSE(f.repeat(7, 1000, "aim 10"));
  EXPECT_TRUE(f.repeat(7, 1000, "aim 10"));
  EXPECT_TRUE(f.repeat(7, 1000, "aim 10"));  // a third delivery too
}

TEST(RepeatFilter, AnotherWriterTimeOrPayloadIsANewSample) {
  RepeatFilter f(8);
  EXPECT_FALSE(f.repeat(7, 1000, "aim 10"));
  EXPECT_FALSE(f.repeat(8, 1000, "aim 10"));  // the same bytes from another writer
  EXPECT_FALSE(f.repeat(7, 1001, "aim 10"));  // written again later (a repeated command)
  EXPECT_FALSE(f.repeat(7, 1000, "aim 11"));
}

TEST(RepeatFilter, RemembersExactlyTheLastWindowSamples) {
  RepeatFilter f(4);
  for (int k = 0; k < 5; ++k) EXPECT_FALSE(f.repeat(1, k, std::to_string(k)));
  EXPECT_FALSE(f.repeat(1, 0, "0"));  // the oldest left the window: taken as new
  for (int k = 2; k < 5; ++k) EXPECT_TRUE(f.repeat(1, k, std::to_string(k)));
}
