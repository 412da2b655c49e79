// The supervisor's end of a child's `--ready-fd` (common/cyclone/ready_fd.hpp): a pipe whose
// write end the child inherits across exec (ChildProcess's inherited_fd) and writes one line to
// once its participant and readers exist. EOF before that line: the child ended first.
#pragma once

#include <functional>
#include <string>

#include "child_process.hpp"

namespace despin::services {

class ReadyPipe {
 public:
  ReadyPipe();  // throws with the reason when the pipe cannot be made
  ~ReadyPipe();
  ReadyPipe(const ReadyPipe&) = delete;
  ReadyPipe& operator=(const ReadyPipe&) = delete;
  // The descriptor to pass to the child (its number in "--ready-fd N" too).
  int child_end() const { return write_fd_; }
  // After the child was started (or failed to start): the child's copy is then the only writer.
  void close_child_end();
  // Runs start() (which starts the child with child_end() inherited), then closes our copy of the
  // child end whether start() returned or threw: EOF once the child exits.
  template <class Start>
  void hand_over(Start&& start) {
    try {
      start();
    } catch (...) {
      close_child_end();
      throw;
    }
    close_child_end();
  }
  enum class Outcome { kReady, kEnded, kStopRequested };
  // Until the child's line (kReady), its EOF (kEnded: it exited before it was ready) or
  // stop_requested() (polled every 50 ms); throws "<who> not ready within T s" after timeout_s.
  Outcome wait(double timeout_s, const std::function<bool()>& stop_requested, const std::string& who);
  // wait() for `child`: true when ready, false once stop_requested(); when it ended first, waits
  // up to 2 s for its exit and throws "<describe()> before it was ready".
  bool wait_for(ChildProcess& child, double timeout_s, const std::function<bool()>& stop_requested,
                const std::function<std::string()>& describe);

 private:
  int read_fd_ = -1, write_fd_ = -1;
};

}  // namespace despin::services
