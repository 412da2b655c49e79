#include "paths/share_dir.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace despin::paths {

std::string share_dir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("DESPIN_SHARE_DIR"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path share = exe.parent_path().parent_path() / "share" / "despin";
  return fs::is_directory(share, ec) ? share.string() : std::string();
}

std::string share_file(const std::string& relative) {
  const std::string dir = share_dir();
  if (dir.empty()) return {};
  const std::string p = dir + "/" + relative;
  std::error_code ec;
  return std::filesystem::exists(p, ec) ? p : std::string();
}

}  // namespace despin::paths
