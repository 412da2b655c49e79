// Other real-time processes on the machine (docs/hil.md, "100 Hz real time"): a process of
// another run whose threads are SCHED_FIFO / SCHED_RR at the services' priority or above takes
// a CPU from the services for as long as it computes (threads of one FIFO level do not preempt
// each other). Read from /proc/PID/stat (policy and rt_priority of each process's main thread).
#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

namespace despin::realtime {

struct RtProcess {
  pid_t pid = 0;
  std::string comm;
  int priority = 0;
};

// Every user process at SCHED_FIFO / SCHED_RR priority >= min_priority except `self` and its
// children (kernel threads, children of kthreadd, are not listed).
std::vector<RtProcess> realtime_processes(int min_priority, pid_t self);

}  // namespace despin::realtime
