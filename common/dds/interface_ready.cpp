#include "dds/interface_ready.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <thread>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include "dds/participant.hpp"

namespace despin::dds {

std::vector<InterfaceAddress> ipv4_interfaces() {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) throw DdsError(std::string("getifaddrs: ") + std::strerror(errno));
  std::vector<InterfaceAddress> out;
  for (const ifaddrs* i = list; i != nullptr; i = i->ifa_next) {
    if (i->ifa_addr == nullptr || i->ifa_addr->sa_family != AF_INET) continue;
    char text[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in*>(i->ifa_addr)->sin_addr, text, sizeof text);
    out.push_back({i->ifa_name, text, (i->ifa_flags & IFF_UP) != 0, (i->ifa_flags & IFF_RUNNING) != 0});
  }
  freeifaddrs(list);
  return out;
}

std::vector<std::string> whitelist_entries(const eprosima::fastdds::dds::DomainParticipantQos& qos) {
  std::vector<std::string> out;
  for (const auto& t : qos.transport().user_transports) {
    const auto* udp = dynamic_cast<const eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(t.get());
    if (udp == nullptr) continue;
    for (const std::string& e : udp->interfaceWhiteList)
      if (std::find(out.begin(), out.end(), e) == out.end()) out.push_back(e);
  }
  return out;
}

std::vector<std::string> not_running(const std::vector<std::string>& whitelist,
                                     const std::vector<InterfaceAddress>& interfaces) {
  std::vector<std::string> out;
  for (const std::string& entry : whitelist) {
    const InterfaceAddress* found = nullptr;
    for (const InterfaceAddress& i : interfaces) {
      if (i.address != entry && i.device != entry) continue;
      if (found == nullptr || (i.running && !found->running)) found = &i;
    }
    if (found == nullptr) {
      out.push_back(entry + " (no interface has it)");
    } else if (!found->running) {
      out.push_back(entry + " (" + found->device + (found->up ? ": up, not running)" : ": down)"));
    }
  }
  return out;
}

std::chrono::milliseconds wait_for_interfaces(const eprosima::fastdds::dds::DomainParticipantQos& qos,
                                              std::string_view who, std::string_view profile,
                                              std::chrono::milliseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const std::vector<std::string> whitelist = whitelist_entries(qos);
  if (whitelist.empty()) return std::chrono::milliseconds(0);
  const auto t0 = Clock::now();
  bool first = true;
  for (;;) {
    const std::vector<std::string> missing = not_running(whitelist, ipv4_interfaces());
    const auto waited = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t0);
    // Running at the first look is no wait, however long getifaddrs took under load.
    if (missing.empty()) return first ? std::chrono::milliseconds(0) : std::max(waited, std::chrono::milliseconds(1));
    first = false;
    if (waited >= timeout) {
      std::string what;
      for (const auto& m : missing) what += (what.empty() ? "" : ", ") + m;
      throw DdsError(std::string(who.empty() ? "DDS participant" : who) + ": interfaceWhiteList of DDS profile '" +
                     std::string(profile) + "' names " + what + ", still so after " +
                     std::to_string(timeout.count()) + " ms; Fast DDS would leave that interface out and the participant would neither send nor "
                     "receive (bring the interface up, or fix the profile's address; docs/hil.md)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace despin::dds
