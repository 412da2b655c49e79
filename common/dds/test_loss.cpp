#include "dds/test_loss.hpp"

#include <cstdlib>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>

namespace despin::dds {

int test_drop_percent() {
  const char* env = std::getenv("DESPIN_TEST_DROP_PERCENT");
  if (env == nullptr || *env == '\0') return 0;
  char* end = nullptr;
  const long p = std::strtol(env, &end, 10);
  if (*end != '\0' || p < 1 || p > 99)
    throw std::invalid_argument(std::string("DESPIN_TEST_DROP_PERCENT=") + env + ": expected an integer 1..99 (percent)");
  return static_cast<int>(p);
}

void use_lossy_transport(eprosima::fastdds::dds::DomainParticipantQos& qos, int percent) {
  namespace rtps = eprosima::fastdds::rtps;
  auto lossy = std::make_shared<rtps::test_UDPv4TransportDescriptor>();
  // Random, not the descriptor's percentages: those drop every n-th submessage of a kind, which
  // resonates with a writer's n destinations (at 20 % and five readers the same reader lost
  // every copy of a sample, retransmissions included, and the run stalled).
  const auto drop = [percent](eprosima::fastrtps::rtps::CDRMessage_t&) {
    thread_local std::minstd_rand rng(std::random_device{}());
    return std::uniform_int_distribution<int>(0, 99)(rng) < percent;
  };
  lossy->drop_data_messages_filter_ = drop;
  lossy->drop_data_frag_messages_filter_ = drop;
  lossy->drop_heartbeat_messages_filter_ = drop;
  lossy->drop_ack_nack_messages_filter_ = drop;
  lossy->drop_gap_messages_filter_ = drop;
  auto& transports = qos.transport().user_transports;
  for (const auto& t : transports) {
    if (const auto* udp = dynamic_cast<const rtps::UDPv4TransportDescriptor*>(t.get())) {
      lossy->sendBufferSize = udp->sendBufferSize;
      lossy->receiveBufferSize = udp->receiveBufferSize;
      lossy->maxInitialPeersRange = udp->maxInitialPeersRange;
    }
  }
  transports.clear();
  transports.push_back(lossy);
  qos.transport().use_builtin_transports = false;
}

}  // namespace despin::dds
