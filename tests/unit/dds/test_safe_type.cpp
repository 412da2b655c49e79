// Issue 14 (found by fuzz/fuzz_dds_samples): a peer's undecodable sample is dropped, never
// thrown into take() nor allowed to allocate what its payload does not hold.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "dds/safe_type.hpp"

namespace despin::dds {
namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

SerializedPayload_t payload_of(const std::vector<std::uint8_t>& bytes) {
  SerializedPayload_t p(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(p.data, bytes.data(), bytes.size());
  p.length = static_cast<std::uint32_t>(bytes.size());
  return p;
}

template <class Generated>
std::vector<std::uint8_t> serialized(typename Generated::type sample) {
  Generated t;
  SerializedPayload_t p(t.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(t.serialize(&sample, &p));
  return std::vector<std::uint8_t>(p.data, p.data + p.length);
}

TEST(SafeType, UnknownEncapsulationIsDroppedNotThrown) {
  std::vector<std::uint8_t> b = serialized<::despin::PointingDisturbancePubSubType>({});
  b[0] = 0x7f;  // no such encapsulation: fastcdr throws BadParamException from the generated code
  SerializedPayload_t p = payload_of(b);
  ::despin::PointingDisturbance sample;
  ::despin::PointingDisturbancePubSubType generated;
  EXPECT_ANY_THROW(generated.deserialize(&p, &sample));  // what take() used to get
  const std::uint64_t before = rejected_samples();
  SafeType<::despin::PointingDisturbancePubSubType> safe;
  EXPECT_FALSE(safe.deserialize(&p, &sample));
  EXPECT_EQ(rejected_samples(), before + 1);
}

TEST(SafeType, MeritMapSequenceLongerThanThePayloadIsDroppedBeforeAllocating) {
  ::despin::MeritMap m;
  m.target_id("dmsp");
  m.n(2);
  m.merit({1.f, 2.f, 3.f, 4.f});
  m.valid({1, 0, 1, 1});
  std::vector<std::uint8_t> b = serialized<::despin::MeritMapPubSubType>(m);
  SafeType<::despin::MeritMapPubSubType> safe;
  ::despin::MeritMap out;
  SerializedPayload_t good = payload_of(b);
  ASSERT_TRUE(safe.deserialize(&good, &out));
  EXPECT_EQ(out.merit().size(), 4u);
  EXPECT_EQ(out.valid()[1], 0);
  // The merit count sits right after pixel_pitch_rad; claim 2^30 floats (4 GiB) in ~70 bytes.
  const std::size_t count_at = b.size() - (4 + 16) - (4 + 4);
  ASSERT_EQ(b[count_at], 4);
  b[count_at + 3] = 0x40;
  SerializedPayload_t bad = payload_of(b);
  const std::uint64_t before = rejected_samples();
  EXPECT_FALSE(safe.deserialize(&bad, &out));
  EXPECT_EQ(rejected_samples(), before + 1);
}

TEST(SafeType, EveryValidSampleStillDecodes) {
  ::despin::TwinState t;
  t.seq(42);
  t.target_id("dmsp");
  t.q_BN_wxyz({1, 0, 0, 0});
  const auto b = serialized<::despin::TwinStatePubSubType>(t);
  SerializedPayload_t p = payload_of(b);
  SafeType<::despin::TwinStatePubSubType> safe;
  ::despin::TwinState out;
  ASSERT_TRUE(safe.deserialize(&p, &out));
  EXPECT_EQ(out.seq(), 42u);
  EXPECT_EQ(out.target_id(), "dmsp");
  EXPECT_EQ(out.q_BN_wxyz()[0], 1.0);
}

}  // namespace
}  // namespace despin::dds
