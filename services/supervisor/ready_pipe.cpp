#include "ready_pipe.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace despin::services {

ReadyPipe::ReadyPipe() {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe2: ") + std::strerror(errno));
  read_fd_ = fds[0];
  write_fd_ = fds[1];
}

ReadyPipe::~ReadyPipe() {
  close_child_end();
  if (read_fd_ >= 0) close(read_fd_);
}

void ReadyPipe::close_child_end() {
  if (write_fd_ >= 0) close(write_fd_);
  write_fd_ = -1;
}

ReadyPipe::Outcome ReadyPipe::wait(double timeout_s, const std::function<bool()>& stop_requested,
                                   const std::string& who) {
  using Clock = std::chrono::steady_clock;
  const auto until = Clock::now() + std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000));
  for (;;) {
    if (stop_requested()) return Outcome::kStopRequested;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
    if (left <= 0) throw std::runtime_error(who + " not ready within " + std::to_string(timeout_s) + " s");
    pollfd p{read_fd_, POLLIN, 0};
    const int n = poll(&p, 1, static_cast<int>(std::min<int64_t>(left, 50)));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw std::runtime_error(who + " readiness: poll: " + std::strerror(errno));
    if (n == 0) continue;
    char c = 0;
    const ssize_t got = read(read_fd_, &c, 1);
    if (got < 0 && errno == EINTR) continue;
    return got == 1 ? Outcome::kReady : Outcome::kEnded;  // its first byte, or EOF (or an error)
  }
}

bool ReadyPipe::wait_for(ChildProcess& child, double timeout_s, const std::function<bool()>& stop_requested,
                         const std::function<std::string()>& describe) {
  switch (wait(timeout_s, stop_requested, child.name())) {
    case Outcome::kReady: return true;
    case Outcome::kStopRequested: return false;
    case Outcome::kEnded: break;
  }
  child.wait_exit(std::chrono::milliseconds(2000));
  throw std::runtime_error(describe() + " before it was ready");
}

}  // namespace despin::services
