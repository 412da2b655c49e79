// The scheduling of despin-console's own threads (the taking thread, the page and WebSocket
// server's I/O thread, the alarm watch, the main loop) apart from Cyclone DDS's threads
// (receive, events, delivery, gc: Cyclone names them, "recv", "tev", "dq.user", ...).
// `despin run --console` starts the console with --below-run: during the run its own working
// threads are SCHED_IDLE, so a run's process that wakes always takes the CPU from them (on a 2-core
// machine a nice-10 thread that has started keeps its core for its time slice, and the pulse
// cycle waited; docs/console.md, "Performance"), while Cyclone's threads keep the process's
// normal scheduling and acknowledge the services' samples on time. From the run's START every
// thread of the console is at nice 10 (until then at the starting nice, for discovery).
#pragma once

#include <string>

namespace despin::console {

// Sets every thread of this process whose name is the process's own (threads Cyclone did not
// name) but the caller to SCHED_IDLE (idle = true) or back to SCHED_OTHER at the process's
// nice value. The caller (the main loop, which takes the stop signals and then stops the rest)
// keeps its scheduling, so a busy machine does not delay the console's stop. Back to
// SCHED_OTHER needs privilege (CAP_SYS_NICE, or RLIMIT_NICE above its default 0): without it
// the threads stay SCHED_IDLE. Returns how many threads it set; throws naming the thread when
// the kernel refuses otherwise.
int set_own_threads_idle(bool idle);

// Sets every thread of this process, Cyclone's too, to this nice value unless it is higher
// already (--below-run, at the run's START: discovery ran at the starting priority, the run's
// pulses come first from then on; docs/console.md, "The START acknowledgement"); raising the
// value needs no privilege. Returns how many threads it set; throws naming the thread when the
// kernel refuses.
int set_all_threads_nice(int nice);

}  // namespace despin::console
