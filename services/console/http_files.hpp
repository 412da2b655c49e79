// Static files of the operator page: a request target resolved to a file inside one of the
// mounted folders, or refused. Refused: a target that is not an absolute path, has "..",
// a backslash, a NUL or a bad %-escape, or whose real path (symlinks followed) leaves its
// folder. No sockets here (ws_server.hpp serves what this resolves).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace despin::console {

struct Mount {
  std::string url_prefix;        // "/" or "/npm/": ends with '/'
  std::filesystem::path folder;  // what the prefix maps to
};

// The file a GET of `target` ("/index.html?x=1") serves, or nullopt (404 for a refused or
// missing path; the caller does not say which). "/" and a folder serve its index.html.
std::optional<std::filesystem::path> resolve_target(const std::vector<Mount>& mounts, std::string_view target);

// The Content-Type of a file by its extension ("application/octet-stream" when unknown).
std::string_view content_type(const std::filesystem::path& file);

}  // namespace despin::console
