#include "distributed_run.hpp"

#include <functional>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "dds/participant.hpp"
#include "kit/service_shell.hpp"
#include "kit/stop_signals.hpp"
#include "mission/cores/target_model.hpp"
#include "mission/estimation/estimator_config.hpp"
#include "host_placement.hpp"
#include "machine_latency.hpp"
#include "process_group.hpp"
#include "console_process.hpp"
#include "handshake_order.hpp"
#include "ground_participant_indices.hpp"
#include "operator_stop.hpp"
#include "run_monitor.hpp"
#include "run_recording.hpp"

namespace despin::services {

namespace {

using Clock = std::chrono::steady_clock;

std::string fmt_s(double s) {
  std::ostringstream o;
  o << s << " s";
  return o.str();
}

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

topology::RunSet run_set(const scenario::LoadedScenario& scn, const DistributedOptions& o) {
  return {.closed_loop = mission::resync_policy(scn) != mission::ResyncPolicy::kNone,
          .recording = !o.record_path.empty(),
          .console = o.console || o.console_attached};
}

const char* pacing_name(scenario::Pacing p) {
  return p == scenario::PACING_LOCKSTEP ? "lockstep" : p == scenario::PACING_REALTIME ? "realtime" : "scaled";
}

// One distributed run: the steps in order, each a few lines over the parts.
class DistributedRun {
 public:
  DistributedRun(dds::Participant& p, Wakeup& wakeup, const scenario::LoadedScenario& scn,
                 const mission::StopRule& stop, const DistributedOptions& options, const HostPlacement& hosts,
                 RunRecording& recording, std::optional<ConsoleProcess>& console, Clock::time_point begun)
      : t_begin_(begun), participant_(p), wakeup_(wakeup), scn_(scn), stop_(stop), options_(options), t_(options.timeouts),
        run_(run_set(scn, options)), dir_(service_dir(options.service_dir)), hosts_(hosts),
        services_(dir_, services_for(scn)), monitor_(p, wakeup, scn, stop.max_pulses, run_),
        recording_(recording), console_(console) {}

  DistributedResult run(const mission::ProgressFn& progress) {
    try {
      if (recording_.joins_last()) {
        monitor_.announce();
        services_.start(service_args(), per_service_args(), launcher(),
                        secure_start_order(services_.names(), options_.security_dir));  // handshake_order.hpp
        wait_for_heartbeats();
        start_console();  // joins while the recorder does: start_recorder waits, start_console does not
        start_recorder();
      } else {
        start_recorder();
        start_console();
        monitor_.announce();
        services_.start(service_args(), per_service_args(), launcher(),
                        secure_start_order(services_.names(), options_.security_dir));  // handshake_order.hpp
      }
      if (hosts_.active()) {
        std::vector<std::string> placed{"despin"};
        placed.insert(placed.end(), services_.names().begin(), services_.names().end());
        if (recording_.on()) placed.push_back("despin-recorder");
        std::cerr << "despin run: hosts " << hosts_.describe(placed) << std::endl;
      }
      if (!options_.pid_file.empty()) services_.write_pid_file(options_.pid_file);
      wait_until_ready();
      // Once more for the recorder (belt and braces since the transient-local fix of
      // docs/mcap.md); the services read only the first.
      if (recording_.on()) monitor_.announce();
      if (options_.latency_probe && !lockstep()) probe_.emplace(options_.rt_priority);
      monitor_.command(despin::RUN_START);
      if (console_) console_->run_started();  // below the run from now on
      monitor_.start_clock();
      t_start_ = Clock::now();
      startup_s_ = std::chrono::duration<double>(t_start_ - t_begin_).count();
      std::cerr << "despin run: services ready on domain " << participant_.domain_id() << " ("
                << topology::names(topology::services_to_launch(run_)) << "), run started ("
                << stop_.max_pulses << " pulses at most)" << std::endl;
      collect(progress);
      const double wall_s = seconds_since(t_start_);
      if (probe_) probe_->stop();
      end_at_operator_stop(monitor_);
      const Clock::time_point t_end = Clock::now();
      stop_all();
      stop_s_ = seconds_since(t_end);
      complete_unless_stopped(monitor_, recording_);
      return result(wall_s);
    } catch (const Interrupted&) {
      stop_all();
      throw;
    } catch (const std::exception& e) {
      stop_all();
      std::optional<DistributedResult> partial;
      if (started_) {
        try {
          monitor_.end_at_last_state();
          partial = result(seconds_since(t_start_));
        } catch (const std::exception& j) {  // what ran does not join: the error alone
          std::cerr << "despin run: no outputs of the failed run: " << j.what() << std::endl;
        }
      }
      if (partial) throw RunFailed(e.what(), std::move(*partial));
      throw;
    } catch (...) {
      stop_all();
      throw;
    }
  }

 private:
  Launcher launcher() const { return run_launcher(hosts_, options_.rt_priority); }

  std::vector<std::string> service_args() const {
    const std::string observers = std::string("despin") + (run_.recording ? ",despin-recorder" : "") +
                                  (run_.console ? ",despin-console" : "");  // topology names
    std::vector<std::string> args{"--domain", std::to_string(participant_.domain_id()),
            "--dds-profile", participant_.profile_file().path,
            "--target-id", monitor_.target_id(),
            "--observers", observers,
            "--discovery-timeout", std::to_string(t_.discovery_s),
            "--scenario-timeout", std::to_string(t_.discovery_s),
            "--rt-priority", std::to_string(options_.rt_priority)};
    if (!options_.security_dir.empty()) args.insert(args.end(), {"--security-dir", options_.security_dir});
    return args;
  }

  // The twin (and in a closed loop the plant) keep their durable state where the supervisor
  // says, so that one killed and started again with the same flag resumes from it
  // (docs/faults.md). Lockstep only: a restart resumes exactly only there, and in real time a
  // file written and renamed before every state put the twin's slot at the mercy of the disk
  // (docs/hil.md, 100 Hz).
  std::map<std::string, std::vector<std::string>> per_service_args() const {
    std::map<std::string, std::vector<std::string>> args;
    if (!lockstep()) return args;
    if (!options_.twin_checkpoint.empty()) args["despin-twin"] = {"--checkpoint", options_.twin_checkpoint};
    if (run_.closed_loop && !options_.plant_journal.empty())
      args["despin-plant"] = {"--journal", options_.plant_journal};
    return args;
  }

  void wait_for_heartbeats() {
    wait_for("no heartbeat after", [&] {
      std::string silent;
      for (const auto& name : services_.names())
        if (!monitor_.status().count(name)) silent += (silent.empty() ? "" : ", ") + name;
      return silent.empty() ? silent : " from " + silent;
    });
  }

  // Polls `pending` (what is still missing, "" when done) until done or the discovery timeout;
  // a dead child or a signal ends the wait at once.
  void wait_for(const std::string& timeout_text, const std::function<std::string()>& pending) {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(t_.discovery_s));
    for (;;) {
      const uint64_t gen = wakeup_.generation();
      if (wakeup_.stop_requested()) throw Interrupted("interrupted before the run started; services stopped");
      check_children();
      monitor_.take_status();
      const std::string missing = pending();
      if (missing.empty()) return;
      if (Clock::now() >= deadline)
        throw std::runtime_error(timeout_text + " " + fmt_s(t_.discovery_s) + missing);
      wakeup_.wait(gen, Clock::now() + std::chrono::milliseconds(50));
    }
  }

  // The operator console listens before the services start; they wait for its readers. An
  // insecure run started it before this participant (run_distributed).
  void start_console() {
    if (!console_) return;
    if (!console_->started()) console_->start(participant_.domain_id(), options_.security_dir);
    console_started_ = true;
    std::cerr << "despin run: operator console " << console_->url() << " (Foxglove WebSocket ws://127.0.0.1:"
              << options_.console_port << "/)" << std::endl;
  }

  void start_recorder() { recording_.start(monitor_, participant_.domain_id()); }

  // A child that ended: an error naming it, unless a replacement may come (a recorder is
  // replaced by the supervisor itself, run_recording.hpp).
  void check_children() {
    if (wakeup_.stop_requested())
      throw Interrupted("interrupted at seq " + std::to_string(monitor_.last_seq()) + "; services stopped");
    recording_.check(monitor_, participant_.domain_id(), started_, lockstep());
    // Before the start the services wait for the console's readers; after it, a console
    // that dies costs the operator the view, not the run.
    if (console_ && console_started_ && !started_ && !console_->running())
      throw std::runtime_error(console_->description() + " before the run started; the services were stopped");
    for (const std::string& what : services_.take_ended()) {
      // Its exit may be seen before the operator's STOP that caused it: up to 1 s for that.
      if (started_ && exit_from_operator_stop(monitor_)) return;
      if (t_.replace_grace_s <= 0.0 || !started_) {
        throw std::runtime_error(what + (started_ ? " during the run at seq " + std::to_string(monitor_.last_seq())
                                                  : " before it was ready") + "; the other services were stopped");
      }
      std::cerr << "despin run: " << what << " at seq " << monitor_.last_seq() << "; waiting up to "
                << t_.replace_grace_s << " s for a replacement" << std::endl;
      dead_.push_back(what);
    }
  }

  void wait_until_ready() {
    wait_for("services not ready after", [&] {
      const std::string waiting = monitor_.not_ready(services_.names());
      recording_.restart_if_stuck(monitor_, participant_.domain_id(), waiting);
      return waiting.empty() ? waiting : ": " + waiting;
    });
  }

  double slot_s() const {  // the twin's slot in real time / scaled pacing
    const auto& r = scn_.proto.run();
    return 1.0 / (scn_.rep_rate_hz * (r.pacing() == scenario::PACING_SCALED ? r.time_scale() : 1.0));
  }

  bool lockstep() const { return scn_.proto.run().pacing() == scenario::PACING_LOCKSTEP; }

  void collect(const mission::ProgressFn& progress) {
    started_ = true;
    std::optional<Clock::time_point> end_seen;
    uint64_t reported = 0;
    Clock::time_point last_loop = Clock::now();
    while (!monitor_.complete()) {
      const uint64_t gen = wakeup_.generation();
      const double since_last_loop = seconds_since(last_loop);  // the loop waits at most 50 ms
      last_loop = Clock::now();
      monitor_.take_operator();
      if (!monitor_.operator_state().stopped) check_children();
      if (monitor_.operator_state().stopped) break;
      monitor_.take_status();
      monitor_.watch_heartbeats(services_.names(), t_.peer_silent_s, since_last_loop);
      const bool any = monitor_.take_samples();
      if (progress && monitor_.last_seq() > reported) {
        reported = monitor_.last_seq();
        progress(reported, stop_.max_pulses);
      }
      if (monitor_.end_seen() && !end_seen) end_seen = Clock::now();
      if (end_seen && seconds_since(*end_seen) > (lockstep() ? t_.end_wait_lockstep_s : t_.end_wait_realtime_s)) {
        if (recording_.on()) return;  // the rest from the recording once it is closed (RunMonitor)
        throw std::runtime_error("pulse-cycle samples lost: " + monitor_.first_gap());
      }
      const double quiet = seconds_since(monitor_.last_progress());
      if (!dead_.empty() && quiet > t_.replace_grace_s) {
        throw std::runtime_error(dead_.front() + "; no replacement within " + fmt_s(t_.replace_grace_s) +
                                 "; the other services were stopped");
      }
      if (quiet > t_.stall_s && !monitor_.operator_state().paused) {
        throw std::runtime_error("no pulse for " + fmt_s(t_.stall_s) + " at seq " +
                                 std::to_string(monitor_.last_seq()) + " (" + monitor_.first_gap() + ")");
      }
      if (!any) wakeup_.wait(gen, Clock::now() + std::chrono::milliseconds(50));
    }
    if (progress) progress(monitor_.last_seq(), stop_.max_pulses);
  }

  void stop_all() {
    if (!services_.empty()) {
      try {
        monitor_.command(despin::RUN_STOP);
      } catch (const std::exception& e) {
        std::cerr << "despin run: RunControl STOP: " << e.what() << std::endl;
      }
      if (console_) console_->run_stopping();  // it stops once the services' writers have left
      for (const auto& what : services_.stop(t_.stop_s, t_.terminate_s))
        if (started_) std::cerr << "despin run: " << what << " while stopping" << std::endl;
      monitor_.take_final_status(services_.names(), std::chrono::seconds(1));  // final counters
    }
    if (console_) console_->request_stop();  // it has the services' last samples: stops with the recorder
    recording_.stop();
    if (console_) console_->stop(t_.stop_s);
  }

  DistributedResult result(double wall_s) {
    RunMonitor::Joined j = monitor_.join();
    DistributedResult out;
    mission::RunResult& r = out.run;
    r.records = std::move(j.pulses.records);
    r.summary_inputs = mission::initial_summary_inputs(scn_, stop_, j.pulses.first);
    r.summary_inputs.final_omega_BN_B_rad_s = j.pulses.last.omega_BN_B_rad_s;
    r.summary_inputs.final_L_N_kgm2_s = j.pulses.last.L_N_kgm2_s;
    r.resync = std::move(j.resync);
    r.resync_stats.true_coupling_scale = j.true_coupling_scale;
    r.resync_stats.counters_known = false;
    RunFigures f;
    f.pacing = pacing_name(scn_.proto.run().pacing());
    f.domain_id = participant_.domain_id();
    f.pulses = r.records.size();
    f.wall_time_s = wall_s;
    f.startup_s = startup_s_;
    f.stop_s = stop_s_;
    f.deadline_misses = j.deadline_misses;
    f.services_replaced = dead_.size();
    f.latency = stage_latencies(monitor_.arrivals(), f.pulses);
    monitor_.add_service_figures(f);
    out.report = to_json(f);
    if (recording_.on()) out.report["recording"] = recording_.report();
    if (console_) out.report["console"] = console_->report();
    if (probe_) out.report["machine_latency"] = probe_->report(j.missed_seqs, monitor_.arrivals(), monitor_.clock_start(), slot_s());
    const auto& op = monitor_.operator_state();
    if (op.commands > 0) out.report["operator"] = {{"commands", op.commands}, {"stopped", op.stopped}};
    if (monitor_.recomputed_aims() > 0) out.report["aims_recomputed"] = monitor_.recomputed_aims();  // lost_aims.hpp
    return out;
  }

  Clock::time_point t_begin_;  // run_distributed() was called
  dds::Participant& participant_;
  Wakeup& wakeup_;
  const scenario::LoadedScenario& scn_;
  mission::StopRule stop_;
  DistributedOptions options_;
  SupervisorTimeouts t_;
  topology::RunSet run_;
  std::string dir_;
  const HostPlacement& hosts_;
  ProcessGroup services_;
  RunMonitor monitor_;
  RunRecording& recording_;                 // run_distributed's: they may start before the participant
  std::optional<ConsoleProcess>& console_;
  std::optional<MachineLatency> probe_;  // --latency-probe, real time
  std::vector<std::string> dead_;
  bool started_ = false, console_started_ = false;  // a secure run starts the console after the first heartbeats
  Clock::time_point t_start_ = Clock::now();
  double startup_s_ = 0.0, stop_s_ = 0.0;
};

}  // namespace

std::vector<std::string> services_for(const scenario::LoadedScenario& scn) {
  std::vector<std::string> names;
  const topology::RunSet run{.closed_loop = mission::resync_policy(scn) != mission::ResyncPolicy::kNone};
  for (const auto* p : topology::services_to_launch(run)) names.push_back(p->name());
  return names;
}

DistributedResult run_distributed(const scenario::LoadedScenario& scn, const mission::StopRule& stop,
                                  const DistributedOptions& options, const mission::ProgressFn& progress) {
  const Clock::time_point begun = Clock::now();
  // On a rig the supervisor joins its own host's namespace first (before any thread exists).
  const HostPlacement hosts = options.hosts_file.empty() ? HostPlacement() : HostPlacement(options.hosts_file, options.place);
  hosts.enter("despin");
  set_rt_priority(options.rt_priority, "despin run");
  Wakeup wakeup;
  // Before any thread exists (DDS, and the TBB / Embree workers of the target model below):
  // threads inherit the blocked stop signals, so only the sigwait thread receives Ctrl-C.
  StopSignals signals([&](int) { wakeup.request_stop(); });
  const SupervisorTimeouts& t = options.timeouts;
  require_service_binaries(service_dir(options.service_dir), services_for(scn));  // named before the observers
  bound_ground_participant_indices(scn, options);
  RunRecording recording(service_dir(options.service_dir), options.record_path, options.security_dir, t.discovery_s,
                         t.recorder_stop_s, run_launcher(hosts, options.rt_priority));
  std::optional<ConsoleProcess> console;
  make_run_console(console, options);  // insecure: started now, before our participant
  try {
    {
      // Refused before any service starts, with despin check's message: the optimiser would
      // otherwise fail inside its first merit map. Also surfaces a mesh the services would refuse.
      const mission::TargetModel model(scn);
      mission::require_laser_outside_target(scn, model);
    }
    // Insecure, on one host: the recorder too, before our participant (run_recording.hpp, spawn);
    // after the check above, so that a refused scenario leaves no recording.
    if (options.security_dir.empty() && !hosts.active())
      recording.spawn(options.domain_id >= 0 ? options.domain_id : dds::domain_id_from_env());
    const auto stopping = [&] { return wakeup.stop_requested(); };
    if ((console && console->started() && !console->wait_ready(t.discovery_s, stopping)) ||
        (recording.spawned() && !recording.wait_spawned(stopping)))
      throw Interrupted("interrupted while despin-console or despin-recorder started; nothing else was started");
    dds::ParticipantOptions po;
    po.profile_file = hosts.active() ? hosts.host("despin").fastdds_profile : options.dds_profile;
    po.allow_non_loopback = hosts.active();  // the rig profile: the host's rig address only
    po.domain_id = options.domain_id;
    po.name = "despin";  // its process in the topology: services take RunControl only from it
    po.security_dir = options.security_dir;
    dds::Participant participant(po);
    DistributedRun run(participant, wakeup, scn, stop, options, hosts, recording, console, begun);
    return run.run(progress);
  } catch (...) {
    recording.stop();  // no-op once the run stopped it
    if (console) console->stop(options.timeouts.stop_s);
    throw;
  }
}

}  // namespace despin::services
