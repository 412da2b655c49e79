// despin-recorder as a child of the distributed run: it joins first, as one more observer of
// every topic (the services wait for its readers too, so nothing of the run escapes the file),
// and stops last, after the services' writers have been acknowledged.
#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "launch_command.hpp"

namespace despin::services {

class RecorderProcess {
 public:
  // Throws naming the binary when it is missing; does not start it.
  RecorderProcess(const std::string& dir, std::string record_path);
  void start(int domain_id, const std::string& security_dir = {});  // security_dir: --security-dir
  void set_launcher(Launcher launch) { launch_ = std::move(launch); }  // on its host (host_placement.hpp)
  bool running();
  std::string description() const;  // "despin-recorder (pid N) exited with status 1"
  // SIGINT (the recorder closes its last chunk and writes the summary), SIGKILL after timeout_s.
  void stop(double timeout_s);
  // summary.json "recording": path, clean exit, the recorder's counters.
  nlohmann::json report() const;

 private:
  std::string path_, record_path_;
  std::unique_ptr<ChildProcess> child_;
  Launcher launch_;
  bool exited_cleanly_ = false;
};

}  // namespace despin::services
