// despin-console as a child of the distributed run (`despin run --console`): it joins before
// the services, as one more observer of every topic (the services wait for its readers, so
// the operator sees the whole run), and stops after the recorder. An insecure run starts it
// even before the supervisor's own participant and waits until it is ready (docs/console.md,
// "The START acknowledgement").
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "child_process.hpp"

namespace despin::services {

class ConsoleProcess {
 public:
  // Throws naming the binary when it is missing; does not start it.
  ConsoleProcess(const std::string& dir, int port, std::string counters_path);
  ~ConsoleProcess();
  ConsoleProcess(const ConsoleProcess&) = delete;
  ConsoleProcess& operator=(const ConsoleProcess&) = delete;
  void start(int domain_id, const std::string& security_dir = {});
  bool started() const { return child_ != nullptr; }
  // Until the console says it is ready (--ready-fd: its participant, readers and page exist):
  // true then, false once stop_requested() (polled every 50 ms); throws if it exits first or is
  // not ready within timeout_s.
  bool wait_ready(double timeout_s, const std::function<bool()>& stop_requested);
  bool running();
  std::string url() const;          // http://127.0.0.1:PORT/
  std::string description() const;  // "despin-console (pid N) exited with status 1"
  // SIGUSR2 with the run's START: the console goes below the run (every thread at nice 10;
  // the pulse cycle's processes come first, it takes what CPU they leave: its readers are deep).
  void run_started();
  // SIGUSR1 with the run's STOP: the console stops by itself once the services' writers have
  // left (it has their last samples then), in parallel with their teardown.
  void run_stopping();
  // SIGINT (the console drains its clients and prints its counters), SIGKILL after timeout_s.
  void stop(double timeout_s);
  // summary.json "console": url, clean exit, the console's counters.
  nlohmann::json report() const;

 private:
  std::string path_, counters_path_;
  int port_;
  std::unique_ptr<ChildProcess> child_;
  int ready_fd_ = -1;  // the read end of the console's --ready-fd pipe
  bool exited_cleanly_ = false;
};

}  // namespace despin::services
