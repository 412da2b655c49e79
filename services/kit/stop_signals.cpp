#include "kit/stop_signals.hpp"

#include <pthread.h>
#include <signal.h>

#include <ctime>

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
  thread_ = std::thread([this, set] {
    const timespec poll{0, 100'000'000};  // 100 ms: lets the destructor end the thread
    while (!done_.load()) {
      const int sig = sigtimedwait(&set, nullptr, &poll);
      if (sig > 0) {
        received_.store(sig);
        if (on_signal_) on_signal_(sig);
      }
    }
  });
}

StopSignals::~StopSignals() {
  done_.store(true);
  thread_.join();
}

void StopSignals::unblock_in_child() {
  const sigset_t set = stop_set();
  sigprocmask(SIG_UNBLOCK, &set, nullptr);
}

}  // namespace despin::services
