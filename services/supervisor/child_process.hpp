// One service process started by the supervisor: fork/exec, non-blocking exit check, signals,
// reaping. The child dies with its parent (PR_SET_PDEATHSIG) so no service outlives a killed
// supervisor.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace despin::services {

class ChildProcess {
 public:
  // Starts `path` with `args` (argv[1..]); throws naming the path if it cannot be executed.
  // A non-empty `stdout_path` receives the child's standard output (truncated first).
  // nice >= 0: the child runs with normal (SCHED_OTHER) scheduling at this nice value whatever
  // the parent's scheduling (an observer that must never take a core from the run), or at the
  // parent's nice value if that is higher; < 0: inherited.
  // inherited_fd >= 0: that one descriptor of the parent's crosses exec too, under its own
  // number (a readiness pipe the child is told of in `args`).
  ChildProcess(std::string name, std::string path, std::vector<std::string> args,
               const std::string& stdout_path = "", int nice = -1, int inherited_fd = -1);
  ~ChildProcess();  // a child still running is killed (SIGKILL) and reaped
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  bool running();                    // reaps the child if it has exited
  void signal(int sig);              // no-op once exited
  bool wait_exit(std::chrono::milliseconds timeout);  // true once exited
  // "exited with status 3", "killed by signal 9 (Killed)"; valid once exited.
  std::string exit_description() const;
  bool exited_cleanly() const;       // exit status 0

 private:
  std::string name_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

}  // namespace despin::services
