#include "log/stderr_lines.hpp"

#include <unistd.h>

#include <cerrno>
#include <iostream>
#include <streambuf>

namespace despin::log {
namespace {

// A streambuf that hands stderr only complete lines (or a full buffer).
class LineBuffer final : public std::streambuf {
 public:
  LineBuffer() { setp(buffer_, buffer_ + sizeof(buffer_)); }

 protected:
  int_type overflow(int_type c) override {
    if (!write_out(pptr() - pbase())) return traits_type::eof();
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    *pptr() = traits_type::to_char_type(c);
    pbump(1);
    if (c == '\n') return write_out(pptr() - pbase()) ? c : traits_type::eof();
    return c;
  }
  // std::endl and the unit-buffered flush after every `<<` land here: only whole lines leave.
  int sync() override {
    std::ptrdiff_t upto = pptr() - pbase();
    while (upto > 0 && pbase()[upto - 1] != '\n') --upto;
    return write_out(upto) ? 0 : -1;
  }

 public:
  void write_all() { write_out(pptr() - pbase()); }


 private:
  bool write_out(std::ptrdiff_t n) {
    const char* p = pbase();
    std::ptrdiff_t left = n;
    while (left > 0) {
      const ssize_t w = ::write(STDERR_FILENO, p, static_cast<size_t>(left));
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) break;  // stderr gone: drop the line rather than block or throw
      p += w;
      left -= w;
    }
    const std::ptrdiff_t rest = (pptr() - pbase()) - n;
    std::char_traits<char>::move(buffer_, pbase() + n, static_cast<size_t>(rest));
    setp(buffer_, buffer_ + sizeof(buffer_));
    pbump(static_cast<int>(rest));
    return true;
  }
  char buffer_[4096];
};

// Writes what is left (a last line without '\n') when the process ends normally.
struct Installed {
  LineBuffer buffer;
  std::streambuf* previous = nullptr;
  ~Installed() {
    std::cerr.flush();
    buffer.write_all();
    std::cerr.rdbuf(previous);
  }
};

}  // namespace

void whole_lines_on_stderr() {
  static Installed* installed = [] {
    static Installed i;
    i.previous = std::cerr.rdbuf(&i.buffer);
    return &i;
  }();
  (void)installed;
}

}  // namespace despin::log
