#include "handshake_order.hpp"

#include <algorithm>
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

ServiceStartOrder secure_start_order(const std::vector<std::string>& services, const std::string& security_dir) {
  if (security_dir.empty()) return {};
  return {handshake_start_order(services, security_dir), kHandshakeStartGap};
}

}  // namespace despin::services
