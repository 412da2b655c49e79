// DDS Security for a ground (Cyclone DDS 0.10) participant: the <Security> configuration of
// one process's identity (docs/security.md), appended to CYCLONEDDS_URI before the participant
// is created, so the loopback profile stays the one place for transport settings.
#pragma once

#include <string>

#include "security/identity_files.hpp"

namespace despin::ground {

// <CycloneDDS><Domain Id="any"><Security>...: the builtin authentication, access control and
// cryptography plugins of libddsc0debian with these files.
std::string security_config_xml(const security::IdentityFiles& files);

// Checks the identity of `process` in `security_dir` (security::check_identity) and appends
// its security configuration to CYCLONEDDS_URI. Throws security::SecurityError.
void enable_security(const std::string& security_dir, const std::string& process);

}  // namespace despin::ground
