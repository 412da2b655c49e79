// DDS Security documents made from the topology: every process's permissions grant exactly
// what the topology says (read back from the XML), the laser command path has one writer per
// topic, and the governance covers the domain range asked for.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>

#include "topology/topology.hpp"
#include "topology/topology_security.hpp"

using namespace despin::topology;

namespace {

// The topics inside <publish>...</publish> (or subscribe) of a permissions document.
std::set<std::string> read_back(const std::string& xml, const std::string& element) {
  std::set<std::string> out;
  const std::regex block("<" + element + ">([\\s\\S]*?)</" + element + ">");
  const std::regex topic("<topic>([^<]*)</topic>");
  for (auto b = std::sregex_iterator(xml.begin(), xml.end(), block); b != std::sregex_iterator(); ++b) {
    const std::string inner = (*b)[1];
    for (auto t = std::sregex_iterator(inner.begin(), inner.end(), topic); t != std::sregex_iterator(); ++t)
      out.insert((*t)[1]);
  }
  return out;
}

std::string permissions_of(const std::string& name) {
  return permissions_xml(process(name), "CN=" + name + ",O=despin,C=NL", {190, 195}, {});
}

}  // namespace

TEST(TopologySecurity, EveryGrantIsExactlyTheTopology) {
  for (const auto& p : despin_topology().process()) {
    const std::string xml = permissions_of(p.name());
    std::set<std::string> pub, sub;
    for (const auto& t : despin_topology().topic()) {
      if (publishes(p, t.type())) pub.insert(t.name());
      if (subscribes(p, t.type())) sub.insert(t.name());
    }
    EXPECT_EQ(read_back(xml, "publish"), pub) << p.name();
    EXPECT_EQ(read_back(xml, "subscribe"), sub) << p.name();
    EXPECT_EQ(xml.find("<topic>*</topic>"), std::string::npos) << p.name() << ": wildcards are expanded";
    EXPECT_NE(xml.find("<subject_name>CN=" + p.name() + ",O=despin,C=NL</subject_name>"), std::string::npos);
    EXPECT_NE(xml.find("<default>DENY</default>"), std::string::npos);
    EXPECT_NE(xml.find("<min>190</min><max>195</max>"), std::string::npos);
  }
}

TEST(TopologySecurity, TheLaserCommandPathHasOneWriterPerTopic) {
  const std::map<std::string, std::set<std::string>> only = {
      {"despin_AimCommand", {"despin-optimiser"}},
      {"despin_RunControl", {"despin", "despin-console"}},
      {"despin_OperatorAction", {"despin-console"}},
      {"despin_Alarm", {"despin-console"}},
      {"despin_ScenarioAnnouncement", {"despin"}},
      {"despin_PulseResult", {"despin-tracer"}},
      {"despin_RotationMeasurement", {"despin-plant", "despin-replay"}},
  };
  for (const auto& [topic, writers] : only) {
    std::set<std::string> granted;
    for (const auto& p : despin_topology().process())
      if (read_back(permissions_of(p.name()), "publish").count(topic)) granted.insert(p.name());
    EXPECT_EQ(granted, writers) << topic;
  }
}

TEST(TopologySecurity, TheRecorderSubscribesToAllAndPublishesOnlyItsHeartbeat) {
  const std::string xml = permissions_of("despin-recorder");
  EXPECT_EQ(read_back(xml, "subscribe").size(), static_cast<size_t>(despin_topology().topic_size()));
  // Its heartbeat with samples_dropped (the console's recorder_drops alarm, docs/console.md).
  EXPECT_EQ(read_back(xml, "publish"), (std::set<std::string>{"despin_ServiceStatus"}));
}

TEST(TopologySecurity, TheReplayMayNotDriveThePulseCycle) {
  const auto pub = read_back(permissions_of("despin-replay"), "publish");
  EXPECT_EQ(pub, (std::set<std::string>{"despin_RotationMeasurement"}));
  // It reads its own samples back on a private partition to learn the type (docs/mcap.md),
  // and the heartbeats that tell it a live run is on the domain (--live refused).
  EXPECT_EQ(read_back(permissions_of("despin-replay"), "subscribe"),
            (std::set<std::string>{"despin_RotationMeasurement", "despin_ServiceStatus"}));
}

// docs/security.md, "What is signed and what is encrypted": every RTPS message, discovery
// and liveliness encrypted; the command path's submessages also signed with per-writer keys,
// in rules before the catch-all (the first matching rule applies); no payload encryption.
TEST(TopologySecurity, GovernanceEncryptsMessagesAndProtectsTheCommandPath) {
  const std::string xml = governance_xml({181, 199});
  EXPECT_NE(xml.find("<min>181</min><max>199</max>"), std::string::npos);
  EXPECT_NE(xml.find("<allow_unauthenticated_participants>false<"), std::string::npos);
  EXPECT_NE(xml.find("<enable_join_access_control>true<"), std::string::npos);
  for (const char* kind : {"discovery", "liveliness", "rtps"})
    EXPECT_NE(xml.find(std::string("<") + kind + "_protection_kind>ENCRYPT<"), std::string::npos) << kind;
  const size_t catch_all = xml.find("<topic_expression>*</topic_expression>");
  ASSERT_NE(catch_all, std::string::npos);
  const auto kind_after = [&](size_t at) {
    const std::string open = "<metadata_protection_kind>";
    const size_t b = xml.find(open, at) + open.size();
    return xml.substr(b, xml.find('<', b) - b);
  };
  EXPECT_EQ(kind_after(catch_all), "NONE");
  for (const char* topic : {"despin_AimCommand", "despin_PulseResult", "despin_RunControl", "despin_ScenarioAnnouncement"}) {
    const size_t rule = xml.find(std::string("<topic_expression>") + topic + "<");
    ASSERT_NE(rule, std::string::npos) << topic;
    EXPECT_LT(rule, catch_all) << topic;
    EXPECT_EQ(kind_after(rule), kCommandPathProtection) << topic;
  }
  EXPECT_EQ(xml.find("<data_protection_kind>ENCRYPT"), std::string::npos);
  EXPECT_EQ(xml.find("<data_protection_kind>SIGN"), std::string::npos);
}

TEST(TopologySecurity, DomainRangesAreChecked) {
  EXPECT_EQ(parse_domain_range("190-195").min, 190);
  EXPECT_EQ(parse_domain_range("190-195").max, 195);
  EXPECT_EQ(parse_domain_range("7").max, 7);
  for (const char* bad : {"", "x", "5-", "9-3", "0-233", "0-231", "231", "-1", "1-2x"})
    EXPECT_THROW(parse_domain_range(bad), std::invalid_argument) << bad;
}

TEST(TopologySecurity, SubjectNamesAreEscapedAndRequired) {
  const auto& p = process("despin-twin");
  EXPECT_NE(permissions_xml(p, "CN=a&b", {}, {}).find("CN=a&amp;b"), std::string::npos);
  EXPECT_THROW(permissions_xml(p, "", {}, {}), std::invalid_argument);
}
