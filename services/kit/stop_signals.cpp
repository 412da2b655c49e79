#include "kit/stop_signals.hpp"

#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/eventfd.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace despin::services {

void Wakeup::notify() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++generation_;
  }
  cv_.notify_all();
}

void Wakeup::request_stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    ++generation_;
  }
  cv_.notify_all();
}

bool Wakeup::stop_requested() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stop_;
}

uint64_t Wakeup::generation() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return generation_;
}

void Wakeup::wait(uint64_t seen, std::chrono::steady_clock::time_point until) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_until(lock, until, [&] { return stop_ || generation_ != seen; });
}

namespace {
sigset_t stop_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}
}  // namespace

StopSignals::StopSignals(std::function<void(int)> on_signal) : on_signal_(std::move(on_signal)) {
  const sigset_t set = stop_set();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  // The signals through a signalfd, the destructor through an eventfd: the thread sleeps in
  // poll() until either, so the destructor ends it at once. (It used to poll sigtimedwait every
  // 100 ms, and every process's exit waited up to that long for it: 0-100 ms at the end of
  // every despin run and every service's stop; docs/console-performance-log.md, "Every run's
  // end was on a 100 ms tick".)
  signal_fd_ = signalfd(-1, &set, SFD_CLOEXEC);
  wake_fd_ = eventfd(0, EFD_CLOEXEC);
  if (signal_fd_ < 0 || wake_fd_ < 0) {
    const int err = errno;
    if (signal_fd_ >= 0) close(signal_fd_);
    if (wake_fd_ >= 0) close(wake_fd_);
    throw std::runtime_error(std::string("StopSignals: signalfd/eventfd: ") + std::strerror(err));
  }
  thread_ = std::thread([this] {
    pollfd fds[2] = {{signal_fd_, POLLIN, 0}, {wake_fd_, POLLIN, 0}};
    for (;;) {
      if (poll(fds, 2, -1) < 0) {
        if (errno == EINTR) continue;
        return;  // cannot wait any more; the destructor still joins
      }
      if (fds[1].revents != 0) return;  // the destructor
      if ((fds[0].revents & (POLLERR | POLLHUP | POLLNVAL)) != 0) return;  // the signalfd is gone: no spin
      signalfd_siginfo info{};
      if ((fds[0].revents & POLLIN) != 0 && read(signal_fd_, &info, sizeof info) == static_cast<ssize_t>(sizeof info)) {
        const int sig = static_cast<int>(info.ssi_signo);
        received_.store(sig);
        if (on_signal_) on_signal_(sig);
      }
    }
  });
}

StopSignals::~StopSignals() {
  const uint64_t one = 1;
  (void)!write(wake_fd_, &one, sizeof one);
  thread_.join();
  close(signal_fd_);
  close(wake_fd_);
}

void StopSignals::unblock_in_child() {
  const sigset_t set = stop_set();
  sigprocmask(SIG_UNBLOCK, &set, nullptr);
}

}  // namespace despin::services
