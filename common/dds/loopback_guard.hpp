// Loopback guard: despin programs and tests only ever talk over 127.0.0.1 unless a user
// explicitly asks for a multi-host profile (docs/architecture.md).
//
// Three checks, all before the first DomainParticipant exists:
//   1. a profile file is known: --dds-profile, else FASTRTPS_DEFAULT_PROFILES_FILE, else the
//      data directory's dds/fastdds-loopback.xml (paths/share_dir.hpp); none of them -> LoopbackGuardError;
//   2. the file is exported as FASTRTPS_DEFAULT_PROFILES_FILE so that Fast DDS itself (and
//      any participant created behind our back) uses it;
//   3. the participant QoS of the chosen profile is loopback only (check_loopback_only).
// Processes catch LoopbackGuardError at main(), print what() and exit non-zero.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace eprosima::fastdds::dds {
class DomainParticipantQos;
}

namespace despin::dds {

class LoopbackGuardError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ProfileFile {
  std::string path;
  std::string origin;  // "--dds-profile", "FASTRTPS_DEFAULT_PROFILES_FILE" or "default (share/despin/dds)"
};

// Resolves the profile file (rule 1 above); the file must exist and be readable.
// explicit_path: the value of a --dds-profile flag, empty when not given.
ProfileFile resolve_profile_file(std::string_view explicit_path = {});

// The data directory's loopback profile (share/despin/dds/fastdds-loopback.xml), "" if absent.
std::string default_profile_path();

// Throws LoopbackGuardError naming the first offending setting unless every way the
// participant could send or receive is bound to 127.0.0.0/8:
//   - builtin transports off (they would open UDPv4 on every interface);
//   - every user transport is UDPv4 with a non-empty interface whitelist of 127.x.x.x
//     addresses, or shared memory (host-local by construction);
//   - every unicast locator (metatraffic, default, initial peers) is UDPv4 127.x.x.x or SHM;
//   - no multicast locator at all.
void check_loopback_only(const eprosima::fastdds::dds::DomainParticipantQos& qos,
                         std::string_view profile_name);

// DESPIN_DOMAIN_ID, 0 when unset. Valid range 0..232 (RTPS port mapping with the default
// port base 7400 and domain gain 250 stays below 65536); anything else throws
// std::invalid_argument naming the variable and the value.
int domain_id_from_env();

}  // namespace despin::dds
