#include "handshake_order.hpp"

#include <algorithm>
#include <iostream>
#include <utility>

#include "security/guid_prefix.hpp"
#include "security/identity_files.hpp"

namespace despin::services {

std::vector<std::string> handshake_start_order(const std::vector<std::string>& services,
                                               const std::string& security_dir) {
  std::vector<std::pair<security::GuidPrefix6, std::string>> keyed;
  for (const auto& name : services)
    keyed.emplace_back(security::guid_prefix_of_certificate(security::identity_files(security_dir, name).certificate), name);
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::string> out;
  for (auto& [prefix, name] : keyed) out.push_back(std::move(name));
  return out;
}

std::string supervisor_handshake_warning(const std::vector<std::string>& services, const std::string& security_dir) {
  const auto prefix_of = [&](const std::string& name) {
    return security::guid_prefix_of_certificate(security::identity_files(security_dir, name).certificate);
  };
  const security::GuidPrefix6 supervisor = prefix_of("despin");
  std::string above;
  for (const auto& name : services)
    if (prefix_of(name) > supervisor) above += (above.empty() ? "" : ", ") + name;
  if (above.empty()) return "";
  return "the identity of despin has a smaller GUID prefix than " + above +
         "'s: their handshakes may end 0.5 s late (Fast DDS repeats a dropped request after 0.5 s; "
         "docs/security.md, \"Start order\"; make-pki.sh's subject names avoid it)";
}

ServiceStartOrder secure_start_order(const std::vector<std::string>& services, const std::string& security_dir) {
  if (security_dir.empty()) return {};
  if (const std::string w = supervisor_handshake_warning(services, security_dir); !w.empty())
    std::cerr << "despin run: " << w << std::endl;
  return {handshake_start_order(services, security_dir), kHandshakeStartGap};
}

}  // namespace despin::services
