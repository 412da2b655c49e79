// A service's journal of applied steps (see state_journal.hpp).
#include "kit/state_journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace despin::services {

namespace {

constexpr const char* kMagic = "despin-journal 1 ";

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}

void write_all(int fd, const std::string& text, const std::string& path) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(path, "cannot write the journal");
    done += static_cast<size_t>(n);
  }
}

}  // namespace

StateJournal::StateJournal(std::string path, const std::string& header) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(path_, "cannot open the journal");
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(path_, "cannot read the journal");
    if (n == 0) break;
    text.append(buf, static_cast<size_t>(n));
  }
  const std::string head = kMagic + header;
  // Whole lines only: a kill during the last append may have cut it.
  const size_t whole = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  std::vector<std::string> lines;
  std::istringstream in(text.substr(0, whole));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  size_t keep = whole;
  if (lines.empty() || lines.front() != head) {
    other_run_ = !lines.empty();
    keep = 0;
  } else {
    entries_.assign(lines.begin() + 1, lines.end());
  }
  if (::ftruncate(fd_, static_cast<off_t>(keep)) != 0) fail(path_, "cannot truncate the journal");
  if (::lseek(fd_, 0, SEEK_END) < 0) fail(path_, "cannot seek in the journal");
  if (keep == 0) write_all(fd_, head + "\n", path_);
}

StateJournal::~StateJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void StateJournal::append(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  write_all(fd_, text, path_);  // one write(2) for an entry of any size a pulse makes
}

std::string hex(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%a", v);
  return b;
}

double parse_hex(const std::string& word) {
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (word.empty() || *end != '\0') throw std::runtime_error("journal: '" + word + "' is not a number");
  return v;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> out;
  for (std::string w; s >> w;) out.push_back(w);
  return out;
}

}  // namespace despin::services
