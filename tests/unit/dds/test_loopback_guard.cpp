// The loopback guard (a profile is found, exported, and refused unless it binds to loopback
// only) and the scenario hash, in the test_dds program (its environment loads the loopback
// profile and picks the domain).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "dds/loopback_guard.hpp"
#include "dds/participant.hpp"
#include "dds/scenario_hash.hpp"

namespace despin::dds {
namespace {

const std::string kLoopbackProfile = std::string(DESPIN_SOURCE_DIR) + "/deploy/dds/fastdds-loopback.xml";
const std::string kLanProfile = std::string(DESPIN_SOURCE_DIR) + "/deploy/dds/fastdds-lan.xml";

TEST(LoopbackGuard, ProfileFileResolvesFlagThenEnvironmentThenDefault) {
  EXPECT_EQ(resolve_profile_file(kLoopbackProfile).origin, "--dds-profile");
  EXPECT_EQ(resolve_profile_file().origin, "FASTRTPS_DEFAULT_PROFILES_FILE");
  ::unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  // The default is the data directory's (share/despin beside bin/; here: the checkout's deploy/).
  ::setenv("DESPIN_SHARE_DIR", DESPIN_SOURCE_DIR "/deploy", 1);
  const ProfileFile def = resolve_profile_file();
  ::unsetenv("DESPIN_SHARE_DIR");
  ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", kLoopbackProfile.c_str(), 1);
  EXPECT_EQ(def.origin, "default (share/despin/dds)");
  EXPECT_EQ(def.path, kLoopbackProfile);
  EXPECT_THROW(resolve_profile_file("/nonexistent/despin.xml"), LoopbackGuardError);
}

eprosima::fastdds::dds::DomainParticipantQos loopback_qos() {
  using eprosima::fastrtps::rtps::IPLocator;
  using eprosima::fastrtps::rtps::Locator_t;
  eprosima::fastdds::dds::DomainParticipantQos q;
  q.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = {"127.0.0.1"};
  q.transport().user_transports.push_back(udp);
  Locator_t lo;
  IPLocator::setIPv4(lo, 127, 0, 0, 1);
  q.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(lo);
  q.wire_protocol().builtin.initialPeersList.push_back(lo);
  return q;
}

TEST(LoopbackGuard, RefusesEveryNonLoopbackSetting) {
  EXPECT_NO_THROW(check_loopback_only(loopback_qos(), "lo"));

  auto builtin = loopback_qos();
  builtin.transport().use_builtin_transports = true;
  EXPECT_THROW(check_loopback_only(builtin, "builtin"), LoopbackGuardError);

  auto lan_if = loopback_qos();
  std::static_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(
      lan_if.transport().user_transports[0])->interfaceWhiteList = {"192.168.1.20"};
  EXPECT_THROW(check_loopback_only(lan_if, "lan_if"), LoopbackGuardError);

  auto all_if = loopback_qos();
  std::static_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(
      all_if.transport().user_transports[0])->interfaceWhiteList.clear();
  EXPECT_THROW(check_loopback_only(all_if, "all_if"), LoopbackGuardError);

  auto peer = loopback_qos();
  eprosima::fastrtps::rtps::Locator_t remote;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(remote, 10, 0, 0, 7);
  peer.wire_protocol().builtin.initialPeersList.push_back(remote);
  EXPECT_THROW(check_loopback_only(peer, "peer"), LoopbackGuardError);

  auto mcast = loopback_qos();
  eprosima::fastrtps::rtps::Locator_t group;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(group, 239, 255, 0, 1);
  mcast.wire_protocol().builtin.metatrafficMulticastLocatorList.push_back(group);
  EXPECT_THROW(check_loopback_only(mcast, "mcast"), LoopbackGuardError);
}

// The documented multi-host profile must be refused unless explicitly allowed. Run in a
// fresh process (death-test child) so that only that file is loaded there; the guard
// throws before any participant exists, so nothing is sent.
TEST(LoopbackGuard, LanProfileIsRefusedWithoutExplicitPermission) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        try {
          ParticipantOptions lan;
          lan.profile_file = kLanProfile;
          Participant p(lan);
        } catch (const LoopbackGuardError& e) {
          std::fprintf(stderr, "refused: %s\n", e.what());
          std::_Exit(0);
        }
        std::_Exit(1);
      },
      ::testing::ExitedWithCode(0), "refused: DDS profile 'despin_participant'");
}

TEST(LoopbackGuard, DomainIdComesFromTheEnvironment) {
  const std::string saved = std::getenv("DESPIN_DOMAIN_ID");
  ::setenv("DESPIN_DOMAIN_ID", "17", 1);
  EXPECT_EQ(domain_id_from_env(), 17);
  ::setenv("DESPIN_DOMAIN_ID", "233", 1);
  EXPECT_THROW(domain_id_from_env(), std::invalid_argument);
  ::setenv("DESPIN_DOMAIN_ID", "7x", 1);
  EXPECT_THROW(domain_id_from_env(), std::invalid_argument);
  ::unsetenv("DESPIN_DOMAIN_ID");
  EXPECT_EQ(domain_id_from_env(), 0);
  ::setenv("DESPIN_DOMAIN_ID", saved.c_str(), 1);
  Participant p;
  EXPECT_EQ(p.domain_id(), std::stoi(saved));
}

// FNV-1a 64 reference values (Fowler/Noll/Vo test vectors).
TEST(ScenarioHash, MatchesFnv1a64ReferenceValues) {
  EXPECT_EQ(scenario_hash(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(scenario_hash("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(scenario_hash("foobar"), 0x85944171f73967e8ULL);
}

}  // namespace
}  // namespace despin::dds
