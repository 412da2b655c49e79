#include "security/default_pki.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "security/identity_files.hpp"

namespace despin::security {

namespace fs = std::filesystem;

std::string default_pki_dir() {
  if (const char* env = std::getenv("DESPIN_PKI_DIR"); env != nullptr && *env != '\0') return fs::absolute(env).string();
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path().parent_path() / "etc" / "despin" / "pki").string();
}

void require_pki(const std::string& dir) {
  std::error_code ec;
  if (fs::is_regular_file(fs::path(dir) / "ca.pem", ec) && fs::is_regular_file(fs::path(dir) / "governance.p7s", ec))
    return;
  throw SecurityError("DDS Security is on by default and its PKI " + (dir.empty() ? "(unknown)" : dir) +
                      " is missing or incomplete: make it with `deploy/security/make-pki.sh --out " + dir +
                      "` (deploy/quickstart.sh and the install do), or pass --security-dir DIR; "
                      "--insecure runs without security (development only; docs/security.md)");
}

}  // namespace despin::security
