// Playback control through the Foxglove protocol's parameters (playback_parameters.hpp): what
// is applied, what is refused with a status, and that a refused value changes nothing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "playback_parameters.hpp"

namespace despin::console {
namespace {
using nlohmann::json;

struct FakePlayback : PlaybackControl {
  PlaybackState s{false, 1.0, 3.0, 10.0, 0.0, 0, false};
  PlaybackState state() const override { return s; }
  void set_paused(bool p) override { s.paused = p; }
  void set_rate(double r) override { s.rate = r; }
  void seek(double t) override {
    s.seek_s = t;
    ++s.seeks;
  }
};

json values(const std::string& text) {
  const json m = json::parse(text);
  EXPECT_EQ(m["op"], "parameterValues");
  json out = json::object();
  for (const auto& p : m["parameters"]) out[p["name"].get<std::string>()] = p["value"];
  return out;
}

TEST(PlaybackParameters, GetAllSetSomeAnswerWithTheId) {
  FakePlayback pb;
  auto r = handle_parameter_request(R"({"op":"getParameters","parameterNames":[],"id":"a"})", pb);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->size(), 1u);
  EXPECT_EQ(json::parse(r->at(0))["id"], "a");
  const json all = values(r->at(0));
  EXPECT_EQ(all.size(), 7u);
  EXPECT_EQ(all["playback.duration_s"], 10.0);
  r = handle_parameter_request(
      R"({"op":"setParameters","parameters":[{"name":"playback.paused","value":true},{"name":"playback.rate","value":0},{"name":"playback.seek_s","value":4.5}]})",
      pb);
  ASSERT_EQ(r->size(), 1u);
  EXPECT_TRUE(pb.s.paused);
  EXPECT_EQ(pb.s.rate, 0.0);
  EXPECT_EQ(pb.s.seek_s, 4.5);
  EXPECT_EQ(values(r->at(0)).size(), 3u);  // the values of the parameters set
  EXPECT_EQ(values(r->at(0))["playback.seek_s"], 4.5);
}

TEST(PlaybackParameters, RefusedValuesSayWhyAndChangeNothing) {
  FakePlayback pb;
  const auto r = handle_parameter_request(
      R"({"op":"setParameters","parameters":[{"name":"playback.rate","value":-1},{"name":"playback.seek_s","value":11},
          {"name":"playback.position_s","value":1},{"name":"playback.paused","value":"yes"},{"name":"volume","value":3},{"value":1}],"id":"x"})",
      pb);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->size(), 7u);  // six statuses, then the values
  EXPECT_NE(r->at(0).find("playback.rate -1: allowed range 0..1e6"), std::string::npos) << r->at(0);
  EXPECT_NE(r->at(1).find("playback.seek_s 11: allowed range 0..10"), std::string::npos) << r->at(1);
  EXPECT_NE(r->at(2).find("read-only"), std::string::npos);
  EXPECT_NE(r->at(3).find("a boolean expected"), std::string::npos);
  EXPECT_NE(r->at(4).find("unknown parameter \\\"volume\\\""), std::string::npos) << r->at(4);
  EXPECT_EQ(json::parse(r->at(6))["id"], "x");
  EXPECT_EQ(pb.s.rate, 1.0);
  EXPECT_EQ(pb.s.seeks, 0u);
  EXPECT_FALSE(pb.s.paused);
}

TEST(PlaybackParameters, OtherOpsAreNotTaken) {
  FakePlayback pb;
  EXPECT_FALSE(handle_parameter_request(R"({"op":"subscribe","subscriptions":[]})", pb));
  EXPECT_FALSE(handle_parameter_request("not json", pb));
  const auto r = handle_parameter_request(R"({"op":"getParameters"})", pb);
  ASSERT_TRUE(r);
  EXPECT_NE(r->at(0).find("no \\\"parameterNames\\\" array"), std::string::npos) << r->at(0);
}

}  // namespace
}  // namespace despin::console
