// The service processes of one distributed run: started from the topology's launch list,
// watched (a death is named with its pid, signal and seq), and stopped in three steps
// (RunControl STOP by the caller, then SIGTERM, then SIGKILL), every child reaped.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "launch_command.hpp"
#include "supervisor_options.hpp"

namespace despin::services {

// The order a group's children start in (handshake_order.hpp), with `gap` between two starts.
struct ServiceStartOrder {
  std::vector<std::string> names;  // empty: the group's own order
  std::chrono::milliseconds gap{0};
};

class ProcessGroup {
 public:
  // Checks that every binary exists in `dir` before anything starts (throws naming it).
  ProcessGroup(std::string dir, std::vector<std::string> names);

  // The same flags for every service, plus `extra` ones for the services it names; `launch` (if
  // set) says how each is started on its host; `order`, when it names them, replaces the group's.
  void start(const std::vector<std::string>& args,
             const std::map<std::string, std::vector<std::string>>& extra = {}, const Launcher& launch = {},
             const ServiceStartOrder& order = {});
  void write_pid_file(const std::string& path) const;
  const std::vector<std::string>& names() const { return names_; }

  // Children that ended since the last call: "despin-jitter (pid N) killed by signal 9 (Killed)".
  // They are removed from the group.
  std::vector<std::string> take_ended();

  // SIGTERM after `stop_s` of waiting for a voluntary exit, SIGKILL after `terminate_s` more;
  // reaps all. Returns the names and exit descriptions of those that did not exit cleanly.
  std::vector<std::string> stop(double stop_s, double terminate_s);
  bool empty() const { return children_.empty(); }

 private:
  std::string dir_;
  std::vector<std::string> names_;
  std::vector<std::unique_ptr<ChildProcess>> children_;
};

// The folder of the despin-* binaries: `explicit_dir`, else DESPIN_SERVICE_DIR, else the
// folder of the running binary.
std::string service_dir(const std::string& explicit_dir);
// Throws naming the first of `names` that is not an executable file in `dir`.
void require_service_binaries(const std::string& dir, const std::vector<std::string>& names);

}  // namespace despin::services
