// despin-recorder as a child of the distributed run: it joins first, as one more observer of
// every topic (the services wait for its readers too, so nothing of the run escapes the file),
// and stops last, after the services' writers have been acknowledged.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "launch_command.hpp"
#include "ready_pipe.hpp"

namespace despin::services {

class RecorderProcess {
 public:
  // Throws naming the binary when it is missing; does not start it.
  RecorderProcess(const std::string& dir, std::string record_path);
  // security_dir: --security-dir. with_ready: with --ready-fd, for wait_ready (the first start
  // of an insecure run, before the supervisor's participant; run_recording.hpp).
  void start(int domain_id, const std::string& security_dir = {}, bool with_ready = false);
  // Until it says it is ready: true, false once stop_requested(); throws if it exits first or is
  // not ready within timeout_s. Only after start(..., true).
  bool wait_ready(double timeout_s, const std::function<bool()>& stop_requested);
  void set_launcher(Launcher launch) { launch_ = std::move(launch); }  // on its host (host_placement.hpp)
  bool running();
  std::string description() const;  // "despin-recorder (pid N) exited with status 1"
  // SIGINT (the recorder closes its last chunk and writes the summary), SIGKILL after timeout_s.
  void stop(double timeout_s);
  // After the recorder died during the run: the file it was writing is cut. A new recorder
  // starts on the next file (run.mcap, run.2.mcap, ...; docs/faults.md); returns its path.
  std::string restart(int domain_id, const std::string& security_dir = {});
  // After stop(): each file cut by a recorder's death rebuilt in place (mcap::recover_file),
  // said on stderr with what it kept.
  void recover_cut_files();
  const std::vector<std::string>& files() const { return files_; }
  // summary.json "recording": path, clean exit, the recorder's counters (of the last file);
  // after a restart also "restarts" and "files": every file with its counters, in order.
  nlohmann::json report() const;

 private:
  std::string path_, record_path_;
  std::vector<std::string> files_;  // every file of the run, the current one last
  std::vector<std::string> cut_;    // files a killed recorder left cut
  std::unique_ptr<ChildProcess> child_;
  std::unique_ptr<ReadyPipe> ready_;  // its --ready-fd, with_ready only
  Launcher launch_;
  bool exited_cleanly_ = false;
};

}  // namespace despin::services
