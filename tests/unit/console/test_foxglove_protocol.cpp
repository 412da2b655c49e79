#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "foxglove_protocol.hpp"

namespace despin::console {
namespace {

using nlohmann::json;

TEST(FoxgloveProtocol, MessageDataFrameIsOpcodeSubscriptionTimeAndPayloadLittleEndian) {
  const std::vector<std::uint8_t> payload{0x00, 0x01, 0x00, 0x00, 0xAA};
  const auto f = message_data_frame(0x04030201u, 0x0807060504030201ull, payload);
  const std::vector<std::uint8_t> expect{0x01, 0x01, 0x02, 0x03, 0x04, 0x01, 0x02, 0x03, 0x04,
                                         0x05, 0x06, 0x07, 0x08, 0x00, 0x01, 0x00, 0x00, 0xAA};
  EXPECT_EQ(f, expect);
}

TEST(FoxgloveProtocol, AdvertiseCarriesEncodingSchemaAndSchemaEncoding) {
  const json j = json::parse(advertise_json({{3, "despin_TwinState", "cdr", "despin::TwinState", "module despin {};", "omgidl"}}));
  EXPECT_EQ(j["op"], "advertise");
  ASSERT_EQ(j["channels"].size(), 1u);
  const auto& c = j["channels"][0];
  EXPECT_EQ(c["id"], 3);
  EXPECT_EQ(c["topic"], "despin_TwinState");
  EXPECT_EQ(c["encoding"], "cdr");
  EXPECT_EQ(c["schemaName"], "despin::TwinState");
  EXPECT_EQ(c["schema"], "module despin {};");
  EXPECT_EQ(c["schemaEncoding"], "omgidl");
  EXPECT_EQ(json::parse(unadvertise_json({3, 4}))["channelIds"], json({3, 4}));
  const json info = json::parse(server_info_json("despin-console", "42"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_TRUE(info["capabilities"].is_array());
  EXPECT_EQ(json::parse(status_json(StatusLevel::Error, "x"))["level"], 2);
}

const auto kTwoChannels = [](std::uint32_t id) { return id == 1 || id == 2; };

TEST(FoxgloveProtocol, SubscribeAndUnsubscribe) {
  Subscriptions s;
  EXPECT_TRUE(s.apply(R"({"op":"subscribe","subscriptions":[{"id":7,"channelId":1},{"id":9,"channelId":2}]})", kTwoChannels).empty());
  EXPECT_EQ(s.subscription_of(1), 7);
  EXPECT_EQ(s.subscription_of(2), 9);
  EXPECT_TRUE(s.apply(R"({"op":"unsubscribe","subscriptionIds":[7]})", kTwoChannels).empty());
  EXPECT_EQ(s.subscription_of(1), -1);
  s.drop_channel(2);
  EXPECT_EQ(s.size(), 0u);
}

TEST(FoxgloveProtocol, BadRequestsAreRefusedWithAReasonAndChangeNothing) {
  Subscriptions s;
  ASSERT_TRUE(s.apply(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})", kTwoChannels).empty());
  const auto one = [&](const char* text) {
    const auto p = s.apply(text, kTwoChannels);
    EXPECT_EQ(p.size(), 1u) << text;
    return p.empty() ? std::string() : p[0];
  };
  EXPECT_NE(one("{not json").find("malformed"), std::string::npos);
  EXPECT_NE(one("[1,2]").find("malformed"), std::string::npos);
  EXPECT_NE(one(R"({"op":"subscribe","subscriptions":[{"id":2,"channelId":99}]})").find("not advertised"), std::string::npos);
  EXPECT_NE(one(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":2}]})").find("already in use"), std::string::npos);
  EXPECT_NE(one(R"({"op":"subscribe","subscriptions":[{"id":5,"channelId":1}]})").find("already has"), std::string::npos);
  EXPECT_NE(one(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})").find("uint32"), std::string::npos);
  EXPECT_NE(one(R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})").find("uint32"), std::string::npos);
  EXPECT_NE(one(R"({"op":"unsubscribe","subscriptionIds":[12]})").find("unknown subscription id 12"), std::string::npos);
  EXPECT_NE(one(R"({"op":"setParameters"})").find("unsupported op"), std::string::npos);
  EXPECT_EQ(s.size(), 1u);
  EXPECT_EQ(s.subscription_of(1), 1);
}

TEST(FoxgloveProtocol, AFloodOfSubscriptionsStopsAtTheLimit) {
  Subscriptions s;
  const auto any = [](std::uint32_t) { return true; };
  json req{{"op", "subscribe"}, {"subscriptions", json::array()}};
  for (std::uint32_t i = 0; i < Subscriptions::kMaxSubscriptions + 10; ++i)
    req["subscriptions"].push_back({{"id", i}, {"channelId", i + 1}});
  const auto problems = s.apply(req.dump(), any);
  EXPECT_EQ(s.size(), Subscriptions::kMaxSubscriptions);
  EXPECT_EQ(problems.size(), 10u);
}

}  // namespace
}  // namespace despin::console
