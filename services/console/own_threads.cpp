#include "own_threads.hpp"

#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace despin::console {
namespace {
std::string first_line(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::string s;
  std::getline(f, s);
  return s;
}

// Calls f(tid, task folder) for every thread of this process; f returns whether it changed it.
// Returns how many it changed.
template <class F>
int for_each_own_thread(F f) {
  int n = 0;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task"))
    n += f(std::stoi(task.path().filename().string()), task.path()) ? 1 : 0;
  return n;
}
}  // namespace

int set_own_threads_idle(bool idle) {
  const std::string own = first_line("/proc/self/comm");
  const sched_param param{};  // priority 0: the only one of SCHED_IDLE and SCHED_OTHER
  const int self = static_cast<int>(gettid());
  return for_each_own_thread([&](int tid, const std::filesystem::path& task) {
    if (first_line(task / "comm") != own) return false;  // a Cyclone thread (or one gone)
    if (tid == self) return false;  // the caller: the main loop, which takes the stop signals
    if (sched_setscheduler(tid, idle ? SCHED_IDLE : SCHED_OTHER, &param) != 0) {
      if (errno == ESRCH) return false;  // ended meanwhile
      // Leaving SCHED_IDLE needs CAP_SYS_NICE or an RLIMIT_NICE above the default 0 (sched(7)):
      // an unprivileged console stays idle for its stop instead of failing it.
      if (!idle && errno == EPERM) return false;
      throw std::runtime_error("thread " + std::to_string(tid) + ": sched_setscheduler(" +
                               (idle ? "SCHED_IDLE" : "SCHED_OTHER") + "): " + std::strerror(errno));
    }
    return true;
  });
}

int set_all_threads_nice(int nice) {
  return for_each_own_thread([&](int tid, const std::filesystem::path&) {
    errno = 0;
    const int current = getpriority(PRIO_PROCESS, static_cast<id_t>(tid));
    if (errno == ESRCH) return false;  // ended meanwhile
    if (errno == 0 && current >= nice) return false;  // already as low: lowering it needs privilege
    if (setpriority(PRIO_PROCESS, static_cast<id_t>(tid), nice) != 0) {
      if (errno == ESRCH) return false;  // ended meanwhile
      throw std::runtime_error("thread " + std::to_string(tid) + ": setpriority(nice " + std::to_string(nice) +
                               "): " + std::strerror(errno));
    }
    return true;
  });
}

}  // namespace despin::console
