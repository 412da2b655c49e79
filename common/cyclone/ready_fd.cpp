#include "cyclone/ready_fd.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <stdexcept>
#include <string>

namespace despin::ground {

void check_ready_fd(int fd) {
  if (fd >= 0 && fcntl(fd, F_GETFD) < 0)
    throw std::invalid_argument("--ready-fd " + std::to_string(fd) + " is not an open file descriptor");
}

void tell_ready(int fd) {
  if (fd < 0) return;
  std::signal(SIGPIPE, SIG_IGN);
  (void)!write(fd, "ready\n", 6);
  close(fd);
}

}  // namespace despin::ground
