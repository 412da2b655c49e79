#include "http_files.hpp"

#include <system_error>

namespace despin::console {
namespace fs = std::filesystem;

namespace {
int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The decoded path of a target, or nullopt when it is not a clean absolute path.
std::optional<std::string> clean_path(std::string_view target) {
  target = target.substr(0, target.find_first_of("?#"));
  if (target.empty() || target.front() != '/') return std::nullopt;
  std::string out;
  for (std::size_t i = 0; i < target.size(); ++i) {
    char c = target[i];
    if (c == '%') {
      if (i + 2 >= target.size()) return std::nullopt;
      const int a = hex(target[i + 1]), b = hex(target[i + 2]);
      if (a < 0 || b < 0) return std::nullopt;
      c = static_cast<char>(a * 16 + b);
      i += 2;
    }
    if (c == '\0' || c == '\\') return std::nullopt;
    out += c;
  }
  std::size_t start = 0;  // no segment may be ".."
  while (start <= out.size()) {
    const std::size_t slash = out.find('/', start);
    const std::size_t end = slash == std::string::npos ? out.size() : slash;
    if (out.compare(start, end - start, "..") == 0) return std::nullopt;
    start = end + 1;
  }
  return out;
}

bool inside(const fs::path& file, const fs::path& folder) {
  auto f = file.begin();
  for (auto d = folder.begin(); d != folder.end(); ++d, ++f)
    if (f == file.end() || *f != *d) return false;
  return true;
}
}  // namespace

std::optional<fs::path> resolve_target(const std::vector<Mount>& mounts, std::string_view target) {
  const auto path = clean_path(target);
  if (!path) return std::nullopt;
  const Mount* best = nullptr;  // the longest prefix wins
  for (const auto& m : mounts)
    if (path->compare(0, m.url_prefix.size(), m.url_prefix) == 0 &&
        (!best || m.url_prefix.size() > best->url_prefix.size()))
      best = &m;
  if (!best) return std::nullopt;
  std::error_code ec;
  const fs::path root = fs::canonical(best->folder, ec);
  if (ec) return std::nullopt;
  fs::path file = fs::weakly_canonical(root / path->substr(best->url_prefix.size()), ec);
  if (ec || !inside(file, root)) return std::nullopt;
  if (fs::is_directory(file, ec)) file /= "index.html";
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  return file;
}

std::string_view content_type(const fs::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json" || ext == ".map") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".ico") return "image/x-icon";
  return "application/octet-stream";
}

}  // namespace despin::console
