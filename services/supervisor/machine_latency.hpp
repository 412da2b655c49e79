// `despin run --latency-probe` (docs/hil.md, "100 Hz real time"): the machine's own wakeup
// latency measured beside the run (common/realtime/latency_probe.hpp, one thread per CPU,
// 1 ms period), and each deadline miss put beside it: coincident with a stall of the machine,
// or the software's own. summary.json "distributed" "machine_latency".
// The probe runs one SCHED_FIFO level above the services: at their level a service thread
// busy for milliseconds on the probe's CPU would delay the probe too (threads of one FIFO
// level do not preempt each other), and a miss the software caused would be put down to the
// machine. One level up, what delays the probe is only what delays any thread of the
// services' priority or higher: the kernel and the hypervisor.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "realtime/latency_probe.hpp"
#include "run_report.hpp"

namespace despin::services {

class MachineLatency {
 public:
  // Starts the probe threads at SCHED_FIFO services_priority + 1 (services_priority 0:
  // normal scheduling, as the services).
  explicit MachineLatency(int services_priority);
  ~MachineLatency();
  // Stops the probe (once; later calls keep the first figures).
  void stop();
  // The figures, with the run's misses classified: arrivals are ns since clock_start
  // (RunMonitor), period_s the slot. Says the summary on stderr too.
  nlohmann::json report(const std::vector<uint64_t>& missed_seqs, const std::vector<PulseArrival>& arrivals,
                        std::chrono::steady_clock::time_point clock_start, double period_s);

 private:
  void watch_others();  // the thread listing other real-time processes

  int priority_, services_priority_;
  std::chrono::steady_clock::time_point started_;
  double probe_s_ = 0.0;  // how long the probe ran
  std::optional<realtime::LatencyProbe> probe_, level_probe_;
  std::vector<realtime::CpuLatency> cpus_, level_cpus_;
  std::atomic<bool> stop_watch_{false};
  std::map<int, std::string> others_;  // pid -> "comm (FIFO n)", written by watcher_ until stop()
  std::thread watcher_;
};

}  // namespace despin::services
