// Interface readiness: a participant is created only once the interfaces its profile binds to
// are RUNNING (docs/hil.md, "A split run that did not discover").
//
// Fast DDS 2.9 reads the host's interfaces once, when a participant's UDPv4 transport is made,
// and leaves out every interface that is not RUNNING (operationally up) at that moment. A
// profile whose interfaceWhiteList names only such interfaces then gets no socket at all: the
// participant never sends or hears anything for its lifetime, and Fast DDS says so in one log
// line ("All whitelist interfaces were filtered out"). A veth end made a moment ago is UP with
// carrier at once but RUNNING only after the kernel's link watch has run, up to ~1 s later;
// a machine's interface at boot is the same. So: wait for them, bounded, and refuse clearly.
#pragma once

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace despin::dds {

struct InterfaceAddress {
  std::string device;   // e.g. "dsp-ground"
  std::string address;  // IPv4, dotted quad
  bool up = false;       // IFF_UP
  bool running = false;  // IFF_RUNNING: what Fast DDS 2.9 requires
};

// The host's IPv4 interface addresses (getifaddrs), in this network namespace.
std::vector<InterfaceAddress> ipv4_interfaces();

// The UDPv4 interfaceWhiteList entries of every user transport of `qos` (addresses or device
// names, as Fast DDS matches them); empty when no transport has a whitelist.
std::vector<std::string> whitelist_entries(const eprosima::fastdds::dds::DomainParticipantQos& qos);

// Each entry of `whitelist` that is on no running interface, described for a message:
// "10.231.0.2 (dsp-ground: up, not running)", "10.231.0.9 (no interface has it)".
// An entry matches an interface by address or by device name, as in Fast DDS.
std::vector<std::string> not_running(const std::vector<std::string>& whitelist,
                                     const std::vector<InterfaceAddress>& interfaces);

// Waits (polling every 20 ms) until every whitelist entry of `qos` is on a running interface.
// Returns how long it waited (0 when ready at once). After `timeout`, throws DdsError naming
// `who`, `profile` and what is still not running.
std::chrono::milliseconds wait_for_interfaces(const eprosima::fastdds::dds::DomainParticipantQos& qos,
                                              std::string_view who, std::string_view profile,
                                              std::chrono::milliseconds timeout);

}  // namespace despin::dds
