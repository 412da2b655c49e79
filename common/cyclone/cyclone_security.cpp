#include "cyclone/cyclone_security.hpp"

#include <cstdlib>

namespace despin::ground {

namespace {
// Where Debian's libddsc0debian keeps the plugins (found by CMake, docs/security.md).
const std::string kPluginDir = DESPIN_CYCLONE_SECURITY_PLUGIN_DIR;

std::string library(const char* name, const char* init, const char* finalize) {
  return std::string("<Library path=\"") + kPluginDir + "/libdds_security_" + name + ".so\" initFunction=\"" +
         init + "\" finalizeFunction=\"" + finalize + "\"/>";
}
// The pre-emptive ACKNACK that Cyclone sends a newly matched writer, 10 ms after matching by
// default, must never share a datagram with the handshake's final message. Cyclone matches a
// Fast DDS peer's volatile-secure writer as soon as it has the handshake reply, so that
// ACKNACK is protected with keys the peer only derives from the final message; Fast DDS 2.9
// drops the rest of a datagram at the first submessage it cannot decode, the final with it,
// then resends its reply forever, which Cyclone 0.10 (handshake done and deleted) ignores: the
// pair never matches. Under load the final leaves ~10 ms after the match, right when the
// ACKNACK is due (docs/security.md, "The lost final handshake message"). 1 s later, it goes
// alone; both vendors' writers announce themselves with heartbeats anyway.
const std::string kHandshakeSafeAcks = "<Internal><PreEmptiveAckDelay>1 s</PreEmptiveAckDelay></Internal>";
}  // namespace

std::string security_config_xml(const security::IdentityFiles& f) {
  return "<CycloneDDS><Domain Id=\"any\"><Security>"
         "<Authentication>" + library("auth", "init_authentication", "finalize_authentication") +
         "<IdentityCA>file:" + f.ca + "</IdentityCA>"
         "<IdentityCertificate>file:" + f.certificate + "</IdentityCertificate>"
         "<PrivateKey>file:" + f.private_key + "</PrivateKey></Authentication>"
         "<AccessControl>" + library("ac", "init_access_control", "finalize_access_control") +
         "<PermissionsCA>file:" + f.ca + "</PermissionsCA>"
         "<Governance>file:" + f.governance + "</Governance>"
         "<Permissions>file:" + f.permissions + "</Permissions></AccessControl>"
         "<Cryptographic>" + library("crypto", "init_crypto", "finalize_crypto") + "</Cryptographic>"
         "</Security>" + kHandshakeSafeAcks + "</Domain></CycloneDDS>";
}

void enable_security(const std::string& security_dir, const std::string& process) {
  const security::IdentityFiles f = security::identity_files(security_dir, process);
  security::check_identity(f);
  const char* uri = std::getenv("CYCLONEDDS_URI");
  const std::string merged = (uri && *uri ? std::string(uri) + "," : std::string()) + security_config_xml(f);
  ::setenv("CYCLONEDDS_URI", merged.c_str(), 1);
}

}  // namespace despin::ground
