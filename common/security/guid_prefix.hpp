// The GUID prefix a secure participant takes from its identity certificate, and so who begins
// the authentication handshake between two participants.
//
// With DDS Security both Fast DDS 2.9 and Cyclone DDS 0.10 derive bytes 0-5 of the participant's
// GUID prefix from its certificate: 0x80 | the first 47 bits of SHA-256 of the DER-encoded
// subject name (deploy/security/make-pki.sh computes the same with the openssl tool), and the
// participant with the smaller prefix sends the handshake request (docs/security.md).
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace despin::security {

using GuidPrefix6 = std::array<std::uint8_t, 6>;

// The prefix of a DER subject name.
GuidPrefix6 guid_prefix_of_subject_der(const std::uint8_t* der, std::size_t size);
// The prefix of the PEM certificate at `path`; throws SecurityError when it cannot be read.
GuidPrefix6 guid_prefix_of_certificate(const std::string& path);
// "fd23dde527cc": as make-pki.sh prints it.
std::string to_hex(const GuidPrefix6& prefix);

}  // namespace despin::security
