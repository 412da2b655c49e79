// The order in which a secure run starts its services (docs/security.md, "Start order").
//
// Fast DDS 2.9 drops an authentication request from a participant it has not discovered yet
// ("not found related remote_participant_key"), and the sender repeats it only after 0.5 s, then
// 1 s (SecurityManager's handshake timer, doubling; not configurable). A participant that has
// just started announces itself before it listens, so a service already running learns of the
// newcomer at once; when that service has the smaller GUID prefix it is the one that begins the
// handshake, and its request reaches a newcomer that does not know it yet. In about a third of
// secure runs one pair of services then authenticated 0.5-2 s late, and the run started late.
// Started from the largest prefix down, every newcomer is the one that begins towards every
// service already running, and it does so only once it has discovered them, when they know it.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "process_group.hpp"

namespace despin::services {

// `services` from the largest GUID prefix of its identity in `security_dir` to the smallest
// (security/guid_prefix.hpp); equal prefixes keep their order. Throws SecurityError naming a
// certificate that cannot be read.
std::vector<std::string> handshake_start_order(const std::vector<std::string>& services,
                                               const std::string& security_dir);

// Between two starts in that order: each participant exists before the next one starts. 0 still
// left one pair late in 1 of 8 runs beside two busy loops, 20 ms in none of 8 (docs/security.md).
inline constexpr std::chrono::milliseconds kHandshakeStartGap{20};

// The supervisor (`despin`) is on the domain before every service, so it is the running one
// towards each newcomer: a service whose prefix sorts above the supervisor's receives the
// supervisor's request before it knows the supervisor, and that pair authenticates 0.5 s late
// whatever the order. make-pki.sh's subject names give the supervisor the largest prefix; a
// PKI of one's own may not. "" when no service sorts above it, else one line naming them.
std::string supervisor_handshake_warning(const std::vector<std::string>& services, const std::string& security_dir);

// A secure run's (`security_dir` set) start order: handshake_start_order with that gap (and
// the supervisor's warning on stderr, if any); an insecure run's: the group's own, all at once.
ServiceStartOrder secure_start_order(const std::vector<std::string>& services, const std::string& security_dir);

}  // namespace despin::services
