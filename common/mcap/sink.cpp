#include "mcap/sink.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace despin::mcap {

FileSink::FileSink(const std::string& path, bool fsync_on_flush) : path_(path), fsync_(fsync_on_flush) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
}

FileSink::~FileSink() {
  if (fd_ >= 0) ::close(fd_);
}

void FileSink::write(std::span<const std::uint8_t> bytes) {
  if (fd_ < 0) throw std::runtime_error(path_ + ": write after close");
  std::size_t off = 0;
  while (off < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + off, bytes.size() - off);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(path_ + ": write failed: " + std::strerror(errno));
    }
    off += static_cast<std::size_t>(n);
  }
}

void FileSink::flush() {
  // write(2) already hands every byte to the kernel: it survives kill -9 of this process.
  if (fsync_ && fd_ >= 0) ::fdatasync(fd_);
}

void FileSink::close() {
  if (fd_ < 0) return;
  flush();
  if (::close(fd_) != 0) {
    fd_ = -1;
    throw std::runtime_error(path_ + ": close failed: " + std::strerror(errno));
  }
  fd_ = -1;
}

}  // namespace despin::mcap
