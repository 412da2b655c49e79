#include "dds/loopback_guard.hpp"

#include "paths/share_dir.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

namespace despin::dds {

namespace {

constexpr const char* kEnvProfile = "FASTRTPS_DEFAULT_PROFILES_FILE";

bool readable(const std::string& path) {
  std::ifstream f(path);
  return f.good();
}

bool is_loopback_v4(const std::string& address) {
  // 127.0.0.0/8, written as a dotted quad.
  unsigned a = 0, b = 0, c = 0, d = 0;
  char tail = 0;
  std::istringstream in(address);
  char dot1 = 0, dot2 = 0, dot3 = 0;
  if (!(in >> a >> dot1 >> b >> dot2 >> c >> dot3 >> d) || dot1 != '.' || dot2 != '.' ||
      dot3 != '.' || (in >> tail) || a > 255 || b > 255 || c > 255 || d > 255) {
    return false;
  }
  return a == 127;
}

void check_locators(const eprosima::fastdds::rtps::LocatorList& list, std::string_view what,
                    std::string_view profile, bool multicast_list) {
  using eprosima::fastrtps::rtps::IPLocator;
  using eprosima::fastrtps::rtps::Locator_t;
  for (const Locator_t& loc : list) {
    if (multicast_list) {
      throw LoopbackGuardError("DDS profile '" + std::string(profile) + "': " +
                               std::string(what) + " holds a multicast locator; loopback " +
                               "profiles allow none");
    }
    if (loc.kind == LOCATOR_KIND_SHM) continue;
    if (loc.kind != LOCATOR_KIND_UDPv4) {
      throw LoopbackGuardError("DDS profile '" + std::string(profile) + "': " +
                               std::string(what) + " holds a locator of kind " +
                               std::to_string(loc.kind) + "; allowed: UDPv4 127.x.x.x or SHM");
    }
    const std::string ip = IPLocator::toIPv4string(loc);
    if (IPLocator::isMulticast(loc) || !is_loopback_v4(ip)) {
      throw LoopbackGuardError("DDS profile '" + std::string(profile) + "': " +
                               std::string(what) + " holds address " + ip +
                               "; allowed: 127.0.0.0/8");
    }
  }
}

}  // namespace

std::string default_profile_path() {
  const std::string p = paths::share_file("dds/fastdds-loopback.xml");
  return (!p.empty() && readable(p)) ? p : std::string();
}

ProfileFile resolve_profile_file(std::string_view explicit_path) {
  ProfileFile out;
  if (!explicit_path.empty()) {
    out = {std::string(explicit_path), "--dds-profile"};
  } else if (const char* env = std::getenv(kEnvProfile); env != nullptr && *env != '\0') {
    out = {env, kEnvProfile};
  } else if (std::string def = default_profile_path(); !def.empty()) {
    out = {def, "default (share/despin/dds)"};
  } else {
    throw LoopbackGuardError(
        std::string("no DDS profile: pass --dds-profile <file> or export ") + kEnvProfile +
        "=<despin>/deploy/dds/fastdds-loopback.xml (refusing to start with Fast DDS "
        "defaults, which use multicast on every network interface)");
  }
  if (!readable(out.path)) {
    throw LoopbackGuardError("DDS profile file '" + out.path + "' (from " + out.origin +
                             ") does not exist or cannot be read");
  }
  return out;
}

void check_loopback_only(const eprosima::fastdds::dds::DomainParticipantQos& qos,
                         std::string_view profile) {
  using eprosima::fastdds::rtps::SharedMemTransportDescriptor;
  using eprosima::fastdds::rtps::UDPv4TransportDescriptor;
  const std::string p(profile);
  if (qos.transport().use_builtin_transports) {
    throw LoopbackGuardError("DDS profile '" + p + "': useBuiltinTransports is true (UDPv4 on " +
                             "every interface); loopback profiles set it false");
  }
  if (qos.transport().user_transports.empty()) {
    throw LoopbackGuardError("DDS profile '" + p + "': no user transport");
  }
  for (const auto& t : qos.transport().user_transports) {
    if (dynamic_cast<const SharedMemTransportDescriptor*>(t.get()) != nullptr) continue;
    const auto* udp = dynamic_cast<const UDPv4TransportDescriptor*>(t.get());
    if (udp == nullptr) {
      throw LoopbackGuardError("DDS profile '" + p + "': a user transport is neither UDPv4 " +
                               "nor shared memory");
    }
    if (udp->interfaceWhiteList.empty()) {
      throw LoopbackGuardError("DDS profile '" + p + "': UDPv4 transport has no " +
                               "interfaceWhiteList (it would bind every interface); " +
                               "allowed: 127.0.0.1");
    }
    for (const std::string& a : udp->interfaceWhiteList) {
      if (!is_loopback_v4(a)) {
        throw LoopbackGuardError("DDS profile '" + p + "': interfaceWhiteList holds " + a +
                                 "; allowed: 127.0.0.0/8");
      }
    }
  }
  const auto& wire = qos.wire_protocol();
  check_locators(wire.builtin.metatrafficUnicastLocatorList, "metatrafficUnicastLocatorList", p,
                 false);
  check_locators(wire.builtin.initialPeersList, "initialPeersList", p, false);
  check_locators(wire.default_unicast_locator_list, "defaultUnicastLocatorList", p, false);
  check_locators(wire.builtin.metatrafficMulticastLocatorList, "metatrafficMulticastLocatorList",
                 p, true);
  check_locators(wire.default_multicast_locator_list, "defaultMulticastLocatorList", p, true);
  if (wire.builtin.metatrafficUnicastLocatorList.empty()) {
    // Fast DDS would then add its default metatraffic locators, multicast 239.255.0.1
    // among them.
    throw LoopbackGuardError("DDS profile '" + p + "': metatrafficUnicastLocatorList is empty " +
                             "(Fast DDS would add multicast discovery); set it to 127.0.0.1");
  }
}

int domain_id_from_env() {
  const char* env = std::getenv("DESPIN_DOMAIN_ID");
  if (env == nullptr || *env == '\0') return 0;
  char* end = nullptr;
  const long v = std::strtol(env, &end, 10);
  if (*end != '\0' || v < 0 || v > 232) {
    throw std::invalid_argument(std::string("DESPIN_DOMAIN_ID='") + env +
                                "': expected an integer in 0..232");
  }
  return static_cast<int>(v);
}

}  // namespace despin::dds
