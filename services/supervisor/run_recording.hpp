// The recording of a distributed run (docs/mcap.md, docs/faults.md): despin-recorder started
// before the services (after them on a secure domain), restarted before START when a secure
// match stays stuck, and replaced on the next file when it dies during the run.
//
// Replacement ("recorder killed"): run.mcap, then run.2.mcap, ... A lockstep run is paused
// (RunControl PAUSE) until the new recorder has subscribed, so that it gets from the writers'
// history (the last 1024 samples per topic) everything the dead one had not flushed; a
// real-time run goes on (1024 samples are 10 s at 100 Hz). The cut file is recovered in place
// when the run ends (RecorderProcess::recover_cut_files); `despin report A.mcap B.mcap` joins
// the files.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "recorder_process.hpp"
#include "run_monitor.hpp"

namespace despin::services {

inline constexpr size_t kRecorderRestarts = 3;  // recorder deaths a run survives

class RunRecording {
 public:
  // `record_path` empty: no recording (every call is a no-op).
  RunRecording(const std::string& dir, const std::string& record_path, const std::string& security_dir,
               double discovery_s, double stop_s, Launcher launch);
  bool on() const { return recorder_.has_value(); }
  // Secure runs start the (Cyclone DDS) recorder after every service has authenticated with
  // the supervisor: fewer handshakes at once. A defence kept from before the cause of the
  // cross-vendor match race was found and fixed (docs/security.md, "The lost final handshake
  // message"). The recorder still gets the latched scenario and run state (the supervisor waits
  // for its readers), and the run starts only once the services have matched it.
  bool joins_last() const { return on() && !security_dir_.empty(); }
  // Starts it with --ready-fd: an insecure run does so before the supervisor's own participant
  // exists (run_distributed), as with the console, and waits for it (wait_spawned): a Cyclone
  // participant that meets an existing Fast DDS one drops that one's first endpoint
  // announcements, which Fast DDS 2.9 repeats only a second later, so the recorder acknowledged
  // the first announcement ~0.85 s late and every recorded run started that much later
  // (docs/console.md, "The START acknowledgement"). start() then only waits for its readers.
  void spawn(int domain_id);
  bool spawned() const { return spawned_unwaited_; }  // spawn() ran, start() has not yet
  // After spawn(): until the recorder's participant and readers exist (--ready-fd); false once
  // stop_requested(); throws if it exits first or is not ready within discovery_s.
  bool wait_spawned(const std::function<bool()>& stop_requested);
  // Starts it unless spawned, and waits until it has subscribed the latched topics (throws after
  // discovery_s).
  void start(RunMonitor& monitor, int domain_id);
  // Before START, on a secure domain: not ready 10 s after the recorder joined, a new recorder
  // authenticates afresh (at most kStartAttempts, said every time). `waiting`: what is missing.
  void restart_if_stuck(RunMonitor& monitor, int domain_id, const std::string& waiting);
  // A recorder that ended: before START an error; during the run it is replaced (at most
  // kRecorderRestarts times, then an error).
  void check(RunMonitor& monitor, int domain_id, bool run_started, bool lockstep);
  // Stops it (SIGINT, SIGKILL after stop_s) and rebuilds the files a death left cut.
  void stop();
  const std::vector<std::string>& files() const;
  nlohmann::json report() const { return recorder_->report(); }

 private:
  static constexpr int kStartAttempts = 3;
  void replace_dead(RunMonitor& monitor, int domain_id, bool lockstep);
  void launch(int domain_id, bool with_ready);  // starts the process, counts the attempt

  std::optional<RecorderProcess> recorder_;
  std::string security_dir_;
  double discovery_s_, stop_s_;
  bool started_ = false;
  bool spawned_unwaited_ = false;  // spawn() ran, start() has not waited for it yet
  int attempts_ = 0;
  std::chrono::steady_clock::time_point started_at_ = std::chrono::steady_clock::now();
};

}  // namespace despin::services
