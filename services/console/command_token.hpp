// The operator's command token (docs/console.md, "Commands"): a bearer token kept in a file
// only its owner can read (mode 0600). The console makes the file at start when it does not
// exist (32 random bytes from /dev/urandom, hex), reads it when it does, and refuses a file
// that others may read or write, or that is not a regular file; the path is printed at start.
// A request carries it as `Authorization: Bearer <token>`; the comparison takes the same time
// wherever the first difference is.
#pragma once

#include <string>
#include <string_view>

namespace despin::console {

class CommandToken {
 public:
  // Makes or reads `path` (see above). Throws std::runtime_error naming the file and the problem.
  static CommandToken open_or_create(const std::string& path);
  // The token as given (tests).
  explicit CommandToken(std::string token) : token_(std::move(token)) {}

  // True when `authorization` (the header's value) is "Bearer <this token>".
  bool accepts(std::string_view authorization) const;
  const std::string& path() const { return path_; }
  bool created() const { return created_; }

 private:
  std::string token_;
  std::string path_;
  bool created_ = false;
};

}  // namespace despin::console
