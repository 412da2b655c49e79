#include "handshake_order.hpp"

#include <algorithm>
#include <iostream>
#include <utility>

#include "security/guid_prefix.hpp"
#include "security/identity_files.hpp"

namespace despin::services {
namespace {

using Keyed = std::vector<std::pair<security::GuidPrefix6, std::string>>;

security::GuidPrefix6 prefix_of(const std::string& name, const std::string& security_dir) {
  return security::guid_prefix_of_certificate(security::identity_files(security_dir, name).certificate);
}

Keyed keyed_by_prefix(const std::vector<std::string>& services, const std::string& security_dir) {
  Keyed keyed;
  for (const auto& name : services) keyed.emplace_back(prefix_of(name, security_dir), name);
  return keyed;
}

std::vector<std::string> largest_first(Keyed keyed) {
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<std::string> out;
  for (auto& [prefix, name] : keyed) out.push_back(std::move(name));
  return out;
}

// The services of `keyed` whose prefix sorts above the supervisor's (its identity is "despin").
std::string warning_for(const Keyed& keyed, const std::string& security_dir) {
  const security::GuidPrefix6 supervisor = prefix_of("despin", security_dir);
  std::string above;
  for (const auto& [prefix, name] : keyed)
    if (prefix > supervisor) above += (above.empty() ? "" : ", ") + name;
  if (above.empty()) return "";
  return "the identity of despin has a smaller GUID prefix than " + above +
         "'s: their handshakes may end 0.5 s late (Fast DDS repeats a dropped request after 0.5 s; "
         "docs/security.md, \"Start order\"; make-pki.sh's subject names avoid it)";
}

}  // namespace

std::vector<std::string> handshake_start_order(const std::vector<std::string>& services,
                                               const std::string& security_dir) {
  return largest_first(keyed_by_prefix(services, security_dir));
}

std::string supervisor_handshake_warning(const std::vector<std::string>& services, const std::string& security_dir) {
  return warning_for(keyed_by_prefix(services, security_dir), security_dir);
}

ServiceStartOrder secure_start_order(const std::vector<std::string>& services, const std::string& security_dir) {
  if (security_dir.empty()) return {};
  Keyed keyed = keyed_by_prefix(services, security_dir);  // each certificate read once
  if (const std::string w = warning_for(keyed, security_dir); !w.empty())
    std::cerr << "despin run: " << w << std::endl;
  return {largest_first(std::move(keyed)), kHandshakeStartGap};
}

}  // namespace despin::services
