// Packet loss for tests (docs/hil.md): DESPIN_TEST_DROP_PERCENT=P (1..99) makes a participant
// send through Fast DDS's test UDPv4 transport (test_UDPv4TransportDescriptor), which drops P %
// of the DATA, DATA_FRAG, HEARTBEAT, ACKNACK and GAP submessages it sends (each one with
// probability P/100, independently), instead of the profile's UDPv4 transport. Participant and
// endpoint discovery messages are never dropped. Only tests set it: the test transport of Fast DDS 2.9 has no
// interface whitelist, so it is accepted only where the participant may leave loopback (the
// namespaced test hosts of deploy/hosts/, `despin run --hosts`), whose only interfaces are
// their own loopback and veth.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace despin::dds {

// 0 when DESPIN_TEST_DROP_PERCENT is unset or empty; throws std::invalid_argument naming the
// variable and the allowed range otherwise.
int test_drop_percent();

// Replaces the UDPv4 user transports of `qos` by the test transport dropping `percent` %,
// keeping their buffer sizes and initial-peers range.
void use_lossy_transport(eprosima::fastdds::dds::DomainParticipantQos& qos, int percent);

}  // namespace despin::dds
