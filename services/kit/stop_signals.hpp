// The process shell's stop path: SIGINT / SIGTERM delivered to one waiting thread (signalfd),
// which calls a callback (typically Wakeup::request_stop, waking the main loop's condition
// variable). No code runs inside an asynchronous signal handler.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

namespace despin::services {

// A condition variable with a generation counter: readers' on_data callbacks call notify(),
// the main loop waits until something new happened, a deadline passed, or stop was requested.
class Wakeup {
 public:
  void notify();
  void request_stop();
  bool stop_requested() const;
  uint64_t generation() const;
  // Returns when generation() != seen, at `until`, or once stop is requested.
  void wait(uint64_t seen, std::chrono::steady_clock::time_point until);

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  uint64_t generation_ = 0;
  bool stop_ = false;
};

class StopSignals {
 public:
  // Blocks SIGINT and SIGTERM in the calling thread. Construct it before any other thread
  // exists (before the DDS participant) so that every thread inherits the mask and only the
  // waiting thread receives them.
  explicit StopSignals(std::function<void(int)> on_signal);
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  int received() const { return received_.load(); }  // 0 or the last signal number

  // In a forked child before exec: unblock the signals again (exec keeps the mask).
  static void unblock_in_child();

 private:
  std::function<void(int)> on_signal_;
  std::atomic<int> received_{0};
  int signal_fd_ = -1;  // SIGINT, SIGTERM (blocked: they arrive only here)
  int wake_fd_ = -1;    // the destructor's wake-up
  std::thread thread_;
};

}  // namespace despin::services
