// DESPIN_TEST_DROP_PERCENT (common/dds/test_loss.hpp): read and checked; the lossy test
// transport replaces the profile's UDPv4 transport; refused on a loopback-only participant,
// because Fast DDS 2.9's test transport has no interface whitelist.
#include <gtest/gtest.h>

#include <cstdlib>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>

#include "dds/participant.hpp"
#include "dds/test_loss.hpp"

using namespace despin::dds;

namespace {
struct DropPercent {
  explicit DropPercent(const char* v) { ::setenv("DESPIN_TEST_DROP_PERCENT", v, 1); }
  ~DropPercent() { ::unsetenv("DESPIN_TEST_DROP_PERCENT"); }
};
}  // namespace

TEST(TestLoss, PercentIsReadAndChecked) {
  EXPECT_EQ(test_drop_percent(), 0);
  {
    DropPercent d("20");
    EXPECT_EQ(test_drop_percent(), 20);
  }
  for (const char* bad : {"0", "100", "5x", "-3"}) {
    DropPercent d(bad);
    try {
      test_drop_percent();
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("expected an integer 1..99"), std::string::npos) << e.what();
    }
  }
}

TEST(TestLoss, TheLossyTransportReplacesUdpKeepingItsSettings) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->maxInitialPeersRange = 32;
  udp->receiveBufferSize = 123456;
  qos.transport().user_transports.push_back(udp);
  use_lossy_transport(qos, 5);
  ASSERT_EQ(qos.transport().user_transports.size(), 1u);
  const auto* lossy = dynamic_cast<const eprosima::fastdds::rtps::test_UDPv4TransportDescriptor*>(
      qos.transport().user_transports[0].get());
  ASSERT_NE(lossy, nullptr);
  EXPECT_EQ(lossy->maxInitialPeersRange, 32u);
  EXPECT_EQ(lossy->receiveBufferSize, 123456u);
  EXPECT_FALSE(qos.transport().use_builtin_transports);
}

TEST(TestLoss, RefusedOnALoopbackOnlyParticipant) {
  DropPercent d("5");
  try {
    Participant p{ParticipantOptions{}};
    ADD_FAILURE() << "a lossy participant was created on the loopback profile";
  } catch (const LoopbackGuardError& e) {
    EXPECT_NE(std::string(e.what()).find("only on the namespaced test hosts"), std::string::npos) << e.what();
  }
}
