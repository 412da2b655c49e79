#include "latency_probe.hpp"

#include <pthread.h>
#include <sched.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

namespace despin::realtime {

namespace {
constexpr int64_t kNsPerS = 1'000'000'000;

int64_t to_ns(const timespec& t) { return static_cast<int64_t>(t.tv_sec) * kNsPerS + t.tv_nsec; }
timespec to_timespec(int64_t ns) {
  timespec t{};
  t.tv_sec = static_cast<time_t>(ns / kNsPerS);
  t.tv_nsec = static_cast<long>(ns % kNsPerS);
  return t;
}

// Touches the top of the stack once, so the loop never page-faults on it (the process's
// mlockall keeps it resident; docs/hil.md).
[[gnu::noinline]] void prefault_stack() {
  volatile char pad[32 * 1024];
  std::memset(const_cast<char*>(pad), 0, sizeof pad);
}
}  // namespace

int64_t monotonic_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return to_ns(t);
}

std::vector<int> online_cpus() {
  std::vector<int> cpus;
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  for (int c = 0; c < n; ++c) cpus.push_back(c);
  return cpus;
}

struct LatencyProbe::Worker {
  CpuLatency figures;
  std::thread thread;

  void run(const ProbeOptions& o, const std::atomic<bool>& stop) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(figures.cpu, &set);
    const bool pinned = pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
    if (o.priority > 0) {
      sched_param p{};
      p.sched_priority = o.priority;
      figures.priority_applied = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
    }
    prefault_stack();
    figures.pinned = pinned;
    double sum_late_ns = 0.0;
    int64_t max_late_ns = 0;
    int64_t due = monotonic_ns() + o.period_ns;
    while (!stop.load(std::memory_order_relaxed)) {
      const timespec t = to_timespec(due);
      while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) != 0) {
      }
      const int64_t now = monotonic_ns();
      const int64_t late = now - due;
      if (sched_getcpu() != figures.cpu) figures.pinned = false;
      ++figures.wakeups;
      sum_late_ns += static_cast<double>(late);
      max_late_ns = std::max(max_late_ns, late);
      if (late > 2'000'000) ++figures.over_2ms;
      if (late > 5'000'000) ++figures.over_5ms;
      if (late > 10'000'000) ++figures.over_10ms;
      if (late > o.stall_ns && figures.stalls.size() < o.max_stalls) figures.stalls.push_back({figures.cpu, due, late});
      // After a stall the next wakeup is a period from now, not the periods missed meanwhile
      // (they would count one stall as many, each a little shorter).
      due = late > o.period_ns ? now + o.period_ns : due + o.period_ns;
    }
    figures.mean_late_us = figures.wakeups ? sum_late_ns / static_cast<double>(figures.wakeups) / 1e3 : 0.0;
    figures.max_late_ms = static_cast<double>(max_late_ns) / 1e6;
  }
};

LatencyProbe::LatencyProbe(ProbeOptions options) : options_(std::move(options)) {
  if (options_.cpus.empty()) options_.cpus = online_cpus();
  for (int cpu : options_.cpus) {
    auto w = std::make_unique<Worker>();
    w->figures.cpu = cpu;
    w->figures.stalls.reserve(options_.max_stalls);
    workers_.push_back(std::move(w));
  }
  for (auto& w : workers_) w->thread = std::thread([this, p = w.get()] { p->run(options_, stop_); });
}

LatencyProbe::~LatencyProbe() { stop(); }

std::vector<CpuLatency> LatencyProbe::stop() {
  stop_ = true;
  std::vector<CpuLatency> out;
  for (auto& w : workers_) {
    if (w->thread.joinable()) w->thread.join();
    out.push_back(w->figures);
  }
  return out;
}

}  // namespace despin::realtime
