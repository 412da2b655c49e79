// The supervisor's side of the domain: it announces the scenario and commands the run
// (writers), and takes every pulse-cycle sample into the pulse join (readers). What it sees
// of pulse k is exactly what `despin report` later rebuilds from the recording.
#pragma once

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "kit/service_shell.hpp"
#include "kit/stop_signals.hpp"
#include "mission/runs/pulse_join.hpp"
#include "mission/runs/resync_record.hpp"
#include "run_report.hpp"
#include "scenario/scenario_loader.hpp"
#include "topology/topology.hpp"

namespace despin::services {

class RunMonitor {
  dds::Writer<despin::ScenarioAnnouncement> scenario_out_;   // the run's scenario (latched)
  dds::Writer<despin::RunControl> control_out_;              // START / STOP (latched)
  dds::Reader<despin::TwinState> state_in_;                  // the records' state (open loop)
  dds::Reader<despin::PointingDisturbance> disturbance_in_;  // arrival times (jitter latency)
  dds::Reader<despin::AimCommand> aim_in_;                   // the records' aim
  dds::Reader<despin::PulseResult> pulse_in_;                // the records' result (open loop)
  dds::Reader<despin::ServiceStatus> status_in_;             // READY, counters, failures
  std::optional<dds::Reader<despin::PlantTruth>> truth_in_;  // closed loop: the records' truth
  dds::Reader<despin::RunControl> operator_in_;              // the operator console's commands

 public:
  RunMonitor(dds::Participant& p, Wakeup& wakeup, const scenario::LoadedScenario& scn, uint64_t max_pulses,
             topology::RunSet run);

  const std::string& target_id() const { return target_id_; }
  void announce();
  void command(despin::RunCommand c);
  // The recorder (an observer of every topic) has subscribed the latched topics.
  bool wait_for_recorder(std::chrono::milliseconds timeout);
  // How many readers the latched writers have matched so far; a restarted recorder's are new
  // matches (the dead recorder's stay matched until its lease ends, so the current count is no sign).
  struct LatchedMatches {
    int scenario = 0, control = 0;
  };
  LatchedMatches latched_matches() const;
  bool wait_for_new_recorder(const LatchedMatches& before, std::chrono::milliseconds timeout);

  void take_status();
  // After the services exited: takes heartbeats until each of `names` has sent its last one
  // (SERVICE_STOPPING or FAILED, with the final counters) or `timeout` passes. A service writes
  // that beat just before it exits; the sample can still be on its way to our reader when the
  // exit is seen (seen: the tracer's final counters missing, 16 pulses short, at 100 Hz).
  void take_final_status(const std::vector<std::string>& names, std::chrono::milliseconds timeout);
  // The operator's commands through despin-console (docs/console.md): PAUSE suspends the stall
  // watch, RESUME restarts it, STOP ends the run (what ran is the result).
  struct OperatorState {
    bool paused = false, stopped = false, fire_held = false;
    uint64_t commands = 0;  // accepted
  };
  void take_operator();
  bool operator_stopped_within(std::chrono::milliseconds timeout);
  const OperatorState& operator_state() const { return operator_; }
  // "" when every service in `names` beats READY (or later) and every supervisor reader has a
  // writer; else what is still missing.
  std::string not_ready(const std::vector<std::string>& names) const;

  void start_clock();
  // The moment of start_clock(): arrivals() are ns since then.
  std::chrono::steady_clock::time_point clock_start() const { return t_start_; }
  bool take_samples();  // true if anything arrived
  // After the run, with the recorder stopped: the samples the supervisor's readers missed (it
  // was frozen or starved while the run went on further than the writers' history of 1024
  // samples, docs/faults.md) taken from the recording, with the live readers' content checks.
  // Returns how many were new to the join.
  uint64_t take_from_recording(const std::string& mcap_path);
  // take_from_recording, then the aims only the tracer got recomputed (lost_aims.hpp), then
  // the join must be complete: says how many samples came from the file, or throws
  // "pulse-cycle samples lost: ... (not in the recording either)".
  void complete_from_recording(const std::vector<std::string>& files);
  uint64_t recomputed_aims() const { return recomputed_aims_; }
  // Says once when a service in `names` has sent no heartbeat for `silent_s` (take_status says
  // when it is heard again). own_stall_s: time since the supervisor's previous loop; beyond
  // silent_s / 2 it says its own loop stalled and judges the heartbeats from now.
  void watch_heartbeats(const std::vector<std::string>& names, double silent_s, double own_stall_s);
  uint64_t last_seq() const { return last_seq_; }
  std::chrono::steady_clock::time_point last_progress() const { return last_progress_; }
  bool end_seen() const { return join_.end_seq().has_value(); }
  bool complete() const;
  std::string first_gap() const;

  // The run's records (the twin's, or the truth's in a closed loop), its first and last
  // state, and the closed loop's resync rows. Throws mission::PulseJoinError at a gap.
  struct Joined {
    mission::PulseJoiner::Joined pulses;
    uint64_t deadline_misses = 0;      // of the twin (realtime)
    std::vector<uint64_t> missed_seqs;  // their seqs
    std::vector<mission::ResyncRecord> resync;
    double true_coupling_scale = 1.0;
  };
  Joined join() const;
  // After a failure: the streams end at their last state (what ran), not at end_of_run.
  void end_at_last_state() {
    join_.allow_truncated();
    truth_join_.allow_truncated();
  }
  // The services' last heartbeat counters and every refused sample, into the run's figures.
  void add_service_figures(RunFigures& f) const;
  const std::vector<PulseArrival>& arrivals() const { return arrivals_.all(); }
  const std::map<std::string, despin::ServiceStatus>& status() const { return status_; }
  // The samples the supervisor refused (wire/sample_checks.hpp), per reason.
  const Rejections& rejected() const { return rejected_; }

 private:
  int64_t now_ns() const;
  bool on_state(const despin::TwinState& s, bool live);
  bool on_aim(const despin::AimCommand& a, bool live);
  bool on_result(const despin::PulseResult& r, bool live);
  bool on_truth(const despin::PlantTruth& t);
  uint64_t recompute_lost_aims();

  Wakeup& wakeup_;
  const scenario::LoadedScenario& scn_;
  topology::RunSet run_;
  std::string target_id_;
  uint64_t max_seq_ = 0;  // the run's last pulse-cycle seq (the end-of-run state's)
  uint64_t command_seq_ = 0;
  bool announced_ = false;
  mission::PulseJoiner join_;        // the twin's pulses
  mission::PulseJoiner truth_join_;  // closed loop: the truth's pulses
  struct TwinSide {                  // closed loop: what a resync row needs of TwinState k
    mission::TwinState state;
    mission::EstimateFigures estimate;
    uint32_t measurements = 0;
  };
  std::vector<std::optional<TwinSide>> twin_side_;
  std::vector<std::optional<mission::TwinState>> truth_states_;
  double true_coupling_scale_ = 1.0;
  PulseArrivals arrivals_;
  std::map<std::string, despin::ServiceStatus> status_;
  struct Heard {  // a service's last heartbeat at the supervisor
    std::chrono::steady_clock::time_point last{};
    bool silent = false;
  };
  std::map<std::string, Heard> heard_;
  Rejections rejected_{"despin"};
  OperatorState operator_;
  uint64_t last_seq_ = 0;
  uint64_t recomputed_aims_ = 0;
  std::chrono::steady_clock::time_point t_start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_progress_ = std::chrono::steady_clock::now();
};

}  // namespace despin::services
