#include "command_token.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace despin::console {
namespace {

std::runtime_error token_error(const std::string& path, const std::string& what) {
  return std::runtime_error("--token-file " + path + ": " + what);
}

std::string random_hex(std::size_t bytes) {
  std::ifstream in("/dev/urandom", std::ios::binary);
  std::string raw(bytes, '\0');
  if (!in.read(raw.data(), static_cast<std::streamsize>(bytes))) throw std::runtime_error("cannot read /dev/urandom");
  static const char* kHex = "0123456789abcdef";
  std::string out;
  for (unsigned char c : raw) {
    out += kHex[c >> 4];
    out += kHex[c & 15];
  }
  return out;
}

bool token_char(char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '-' || c == '_'; }

}  // namespace

CommandToken CommandToken::open_or_create(const std::string& path) {
  CommandToken t("");
  t.path_ = path;
  // O_EXCL: never write into a file someone else made; O_NOFOLLOW: never through a symlink.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
  if (fd >= 0) {
    t.token_ = random_hex(32);
    const std::string line = t.token_ + "\n";
    const bool ok = ::fchmod(fd, 0600) == 0 && ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
    ::close(fd);
    if (!ok) {
      ::unlink(path.c_str());
      throw token_error(path, std::string("cannot write: ") + std::strerror(errno));
    }
    t.created_ = true;
    return t;
  }
  if (errno != EEXIST) throw token_error(path, std::string("cannot create: ") + std::strerror(errno));
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) throw token_error(path, std::string("cannot stat: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw token_error(path, "not a regular file (a symlink or a device is refused)");
  if (st.st_uid != ::geteuid()) throw token_error(path, "owned by another user");
  if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    throw token_error(path, std::string("mode ") + mode + " lets others read or write it; allowed: 0600 (chmod 600 " + path + ")");
  }
  std::ifstream in(path);
  std::string token;
  std::getline(in, token);
  if (token.size() < 16 || token.size() > 256)
    throw token_error(path, "the token on its first line has " + std::to_string(token.size()) + " characters; allowed 16..256");
  for (char c : token)
    if (!token_char(c)) throw token_error(path, "the token may hold only [A-Za-z0-9_-]");
  t.token_ = token;
  return t;
}

bool CommandToken::accepts(std::string_view authorization) const {
  constexpr std::string_view kScheme = "Bearer ";
  if (token_.empty() || authorization.size() != kScheme.size() + token_.size()) return false;
  if (authorization.substr(0, kScheme.size()) != kScheme) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < token_.size(); ++i)
    diff |= static_cast<unsigned char>(authorization[kScheme.size() + i] ^ token_[i]);
  return diff == 0;
}

}  // namespace despin::console
