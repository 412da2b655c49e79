// despin-console as a child of the distributed run (`despin run --console`): it joins before
// the services, as one more observer of every topic (the services wait for its readers, so
// the operator sees the whole run), and stops once the services have exited, while the recorder
// finishes its file.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "ready_pipe.hpp"
#include "supervisor_options.hpp"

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
  // SIGINT: the console drains its clients, prints its counters and exits; not waited for.
  // Once every service has exited it has their last samples (each waited for its readers'
  // acknowledgements), so the run sends this before it stops the recorder: the two stop
  // together instead of one after the other (0.03-0.04 s of a secure main job's stop).
  void request_stop();
  // request_stop() unless done, then waits; SIGKILL after timeout_s.
  void stop(double timeout_s);
  // summary.json "console": url, clean exit, the console's counters.
  nlohmann::json report() const;

 private:
  std::string path_, counters_path_;
  int port_;
  std::unique_ptr<ChildProcess> child_;
  std::unique_ptr<ReadyPipe> ready_;  // its --ready-fd
  bool exited_cleanly_ = false;
  bool stop_requested_ = false;
};

// `despin run --console`'s console into `out` (none without --console). An insecure run's is
// started here, before the supervisor's own participant, which waits for it (wait_ready): a
// Cyclone participant that meets an existing Fast DDS one drops that one's first endpoint
// announcements (they overtake its participant's) and Fast DDS 2.9 repeats them only a second
// later, so the console took START a second late and every short run waited for it at STOP
// (docs/console.md, "The START acknowledgement"). Met the other way round, as the services
// meet it, the endpoints match at once. A secure run's is started by the run after the
// services' first heartbeats (docs/security.md).
void make_run_console(std::optional<ConsoleProcess>& out, const DistributedOptions& o);

}  // namespace despin::services
