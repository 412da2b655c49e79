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
}  // namespace

int set_own_threads_idle(bool idle) {
  const std::string own = first_line("/proc/self/comm");
  const sched_param param{};  // priority 0: the only one of SCHED_IDLE and SCHED_OTHER
  const int self = static_cast<int>(gettid());
  int n = 0;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    if (first_line(task.path() / "comm") != own) continue;  // a Cyclone thread (or one gone)
    const int tid = std::stoi(task.path().filename().string());
    if (tid == self) continue;  // the caller: the main loop, which takes the stop signals
    if (sched_setscheduler(tid, idle ? SCHED_IDLE : SCHED_OTHER, &param) != 0) {
      if (errno == ESRCH) continue;  // ended meanwhile
      // Leaving SCHED_IDLE needs CAP_SYS_NICE or an RLIMIT_NICE above the default 0 (sched(7)):
      // an unprivileged console stays idle for its stop instead of failing it.
      if (!idle && errno == EPERM) continue;
      throw std::runtime_error("thread " + std::to_string(tid) + ": sched_setscheduler(" +
                               (idle ? "SCHED_IDLE" : "SCHED_OTHER") + "): " + std::strerror(errno));
    }
    ++n;
  }
  return n;
}

int set_all_threads_nice(int nice) {
  int n = 0;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    const int tid = std::stoi(task.path().filename().string());
    errno = 0;
    const int current = getpriority(PRIO_PROCESS, static_cast<id_t>(tid));
    if (errno == ESRCH) continue;  // ended meanwhile
    if (errno == 0 && current >= nice) continue;  // already as low: lowering it needs privilege
    if (setpriority(PRIO_PROCESS, static_cast<id_t>(tid), nice) != 0) {
      if (errno == ESRCH) continue;  // ended meanwhile
      throw std::runtime_error("thread " + std::to_string(tid) + ": setpriority(nice " + std::to_string(nice) +
                               "): " + std::strerror(errno));
    }
    ++n;
  }
  return n;
}

}  // namespace despin::console
