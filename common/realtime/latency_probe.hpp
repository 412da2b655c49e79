// The machine's own wakeup latency, measured beside a real-time run (docs/hil.md, "100 Hz real
// time"): one thread per CPU, pinned to it, at the services' SCHED_FIFO priority, sleeping to
// absolute CLOCK_MONOTONIC times 1 ms apart. How late each wakeup is, is what the host (kernel,
// hypervisor) adds before any thread of that priority can run: no process design goes below it.
// Every wakeup later than the stall threshold is kept as a stall with its time, so that a
// deadline miss of the run can be put beside the stalls of the same moment
// (stall_coincidence.hpp). The loop allocates nothing (the stall list is reserved) and does no
// I/O; its stack is touched before the first sleep.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace despin::realtime {

// A wakeup that came late: the thread was due at due_ns (CLOCK_MONOTONIC) and ran at
// due_ns + late_ns. [due_ns, due_ns + late_ns] is the interval during which nothing of the
// probe's priority could run on that CPU.
struct Stall {
  int cpu = 0;
  int64_t due_ns = 0;
  int64_t late_ns = 0;
};

struct ProbeOptions {
  int priority = 0;                 // SCHED_FIFO priority (0: normal scheduling)
  std::vector<int> cpus;            // CPUs to probe (empty: every online CPU)
  int64_t period_ns = 1'000'000;    // 1 ms between wakeups
  int64_t stall_ns = 2'000'000;     // a wakeup later than this is kept as a stall
  size_t max_stalls = 1 << 16;      // per CPU (reserved up front)
};

// What one CPU's probe saw.
struct CpuLatency {
  int cpu = 0;
  bool priority_applied = false;    // SCHED_FIFO at the asked priority (else normal scheduling)
  bool pinned = false;              // pinned to it, and every wakeup ran on it
  uint64_t wakeups = 0;
  double mean_late_us = 0.0, max_late_ms = 0.0;
  uint64_t over_2ms = 0, over_5ms = 0, over_10ms = 0;
  std::vector<Stall> stalls;        // every wakeup later than ProbeOptions::stall_ns
};

class LatencyProbe {
 public:
  explicit LatencyProbe(ProbeOptions options);
  ~LatencyProbe();  // stops the threads
  LatencyProbe(const LatencyProbe&) = delete;
  LatencyProbe& operator=(const LatencyProbe&) = delete;

  // Stops the threads (at their next wakeup) and returns what each CPU saw.
  std::vector<CpuLatency> stop();

 private:
  struct Worker;
  ProbeOptions options_;
  std::atomic<bool> stop_{false};
  std::vector<std::unique_ptr<Worker>> workers_;
};

// The machine's online CPUs, 0 .. n-1 (probed even when the process itself is pinned to fewer).
std::vector<int> online_cpus();
// Now on CLOCK_MONOTONIC, ns (the clock of std::chrono::steady_clock on Linux).
int64_t monotonic_ns();

}  // namespace despin::realtime
