// dds/interface_ready.hpp: a participant is created only once the interfaces its profile's
// whitelist names are RUNNING (Fast DDS 2.9 leaves out the others when it makes the transport).
#include <gtest/gtest.h>

#include <memory>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include "dds/interface_ready.hpp"
#include "dds/participant.hpp"

using namespace despin::dds;

namespace {
eprosima::fastdds::dds::DomainParticipantQos qos_with_whitelist(std::vector<std::string> whitelist) {
  eprosima::fastdds::dds::DomainParticipantQos qos;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = std::move(whitelist);
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(udp);
  return qos;
}
}  // namespace

TEST(InterfaceReady, OnlyRunningInterfacesCount) {
  const std::vector<InterfaceAddress> host{{"lo", "127.0.0.1", true, true},
                                           {"dsp-ground", "10.231.0.2", true, false},
                                           {"eth1", "10.231.0.6", false, false}};
  EXPECT_TRUE(not_running({"127.0.0.1"}, host).empty());
  EXPECT_TRUE(not_running({"lo"}, host).empty());  // Fast DDS also matches device names
  EXPECT_EQ(not_running({"10.231.0.2"}, host), std::vector<std::string>{"10.231.0.2 (dsp-ground: up, not running)"});
  EXPECT_EQ(not_running({"dsp-ground"}, host), std::vector<std::string>{"dsp-ground (dsp-ground: up, not running)"});
  EXPECT_EQ(not_running({"10.231.0.6"}, host), std::vector<std::string>{"10.231.0.6 (eth1: down)"});
  EXPECT_EQ(not_running({"127.0.0.1", "10.231.0.9"}, host), std::vector<std::string>{"10.231.0.9 (no interface has it)"});
  // The same address on a running and a stopped device: it is reachable through the running one.
  const std::vector<InterfaceAddress> twice{{"a", "10.0.0.1", true, false}, {"b", "10.0.0.1", true, true}};
  EXPECT_TRUE(not_running({"10.0.0.1"}, twice).empty());
}

TEST(InterfaceReady, WhitelistEntriesOfEveryUdpTransport) {
  EXPECT_TRUE(whitelist_entries(eprosima::fastdds::dds::DomainParticipantQos()).empty());
  auto qos = qos_with_whitelist({"10.231.0.2", "127.0.0.1"});
  auto second = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  second->interfaceWhiteList = {"127.0.0.1"};
  qos.transport().user_transports.push_back(second);
  EXPECT_EQ(whitelist_entries(qos), (std::vector<std::string>{"10.231.0.2", "127.0.0.1"}));
}

TEST(InterfaceReady, LoopbackIsReadyAtOnce) {
  // This host's loopback runs (every test here talks over it).
  EXPECT_EQ(wait_for_interfaces(qos_with_whitelist({"127.0.0.1"}), "t", "p", std::chrono::milliseconds(0)).count(), 0);
}

TEST(InterfaceReady, AnAbsentAddressIsRefusedAfterTheTimeout) {
  // 192.0.2.0/24 is TEST-NET-1 (RFC 5737): no interface of a test host has it.
  try {
    const auto t0 = std::chrono::steady_clock::now();
    wait_for_interfaces(qos_with_whitelist({"192.0.2.77"}), "despin-tracer", "despin_participant' of 'x.xml",
                        std::chrono::milliseconds(100));
    ADD_FAILURE() << "accepted after " << (std::chrono::steady_clock::now() - t0).count() << " ns";
  } catch (const DdsError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("despin-tracer: interfaceWhiteList of DDS profile 'despin_participant' of 'x.xml' names "
                        "192.0.2.77 (no interface has it), still so after 100 ms"),
              std::string::npos)
        << what;
  }
}
