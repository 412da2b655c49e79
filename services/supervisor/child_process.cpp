#include "child_process.hpp"

#include <fcntl.h>
#include <linux/close_range.h>
#include <signal.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "kit/stop_signals.hpp"

namespace despin::services {

ChildProcess::ChildProcess(std::string name, std::string path, std::vector<std::string> args,
                           const std::string& stdout_path, int nice, int inherited_fd)
    : name_(std::move(name)) {
  int out_fd = -1;
  if (!stdout_path.empty()) {
    out_fd = open(stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (out_fd < 0) throw std::runtime_error("cannot write " + stdout_path + ": " + std::strerror(errno));
  }
  std::vector<char*> argv;
  argv.push_back(path.data());
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // exec errors travel back through a close-on-exec pipe: EOF means exec succeeded.
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe2: ") + std::strerror(errno));
  const pid_t parent = getpid();
  pid_ = fork();
  if (pid_ < 0) {
    close(fds[0]);
    close(fds[1]);
    if (out_fd >= 0) close(out_fd);
    throw std::runtime_error("fork for " + name_ + ": " + std::strerror(errno));
  }
  if (pid_ == 0) {
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);  // the parent died before prctl took effect
    StopSignals::unblock_in_child();
    if (nice >= 0) {  // inherited by every thread the program starts
      const sched_param normal{};
      errno = 0;
      const int current = getpriority(PRIO_PROCESS, 0);  // never below it: that needs privilege
      const int value = errno == 0 && current > nice ? current : nice;
      if (sched_setscheduler(0, SCHED_OTHER, &normal) != 0 || setpriority(PRIO_PROCESS, 0, value) != 0) {
        const int err = errno;  // said by the parent like a failed exec
        (void)!write(fds[1], &err, sizeof err);
        _exit(127);
      }
    }
    if (out_fd >= 0 && dup2(out_fd, STDOUT_FILENO) < 0) _exit(127);  // dup2 clears CLOEXEC
    // Nothing but stdin, stdout and stderr crosses exec: the supervisor's DDS sockets (asio opens
    // them without SOCK_CLOEXEC) were inherited by every child, so a service on another host of
    // the rig held the supervisor's bound ports, and a killed supervisor's ports stayed bound by
    // its children until they exited.
    close_range(3, ~0U, CLOSE_RANGE_CLOEXEC);
    if (inherited_fd >= 0 && fcntl(inherited_fd, F_SETFD, 0) != 0) {
      const int err = errno;
      (void)!write(fds[1], &err, sizeof err);
      _exit(127);
    }
    execv(argv[0], argv.data());
    const int err = errno;
    (void)!write(fds[1], &err, sizeof err);
    _exit(127);
  }
  close(fds[1]);
  if (out_fd >= 0) close(out_fd);
  int err = 0;
  ssize_t n;
  do {
    n = read(fds[0], &err, sizeof err);
  } while (n < 0 && errno == EINTR);
  close(fds[0]);
  if (n == static_cast<ssize_t>(sizeof err)) {
    waitpid(pid_, &status_, 0);
    exited_ = true;
    throw std::runtime_error("cannot start " + name_ + " (" + path + "): " + std::strerror(err));
  }
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && running()) {
    kill(pid_, SIGKILL);
    waitpid(pid_, &status_, 0);
  }
}

bool ChildProcess::running() {
  if (exited_) return false;
  const pid_t r = waitpid(pid_, &status_, WNOHANG);
  if (r == pid_) exited_ = true;
  return !exited_;
}

void ChildProcess::signal(int sig) {
  if (running()) kill(pid_, sig);
}

bool ChildProcess::wait_exit(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

std::string ChildProcess::exit_description() const {
  if (!exited_) return "still running";
  if (WIFEXITED(status_)) return "exited with status " + std::to_string(WEXITSTATUS(status_));
  if (WIFSIGNALED(status_)) {
    const int sig = WTERMSIG(status_);
    return "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return "ended (wait status " + std::to_string(status_) + ")";
}

bool ChildProcess::exited_cleanly() const {
  return exited_ && WIFEXITED(status_) && WEXITSTATUS(status_) == 0;
}

}  // namespace despin::services
