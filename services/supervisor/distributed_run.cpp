#include "distributed_run.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "child_process.hpp"
#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/scenario_hash.hpp"
#include "dds/writer.hpp"
#include "latency_stats.hpp"
#include "service_shell.hpp"
#include "stop_signals.hpp"
#include "wire_convert.hpp"

namespace despin::services {

namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

std::string fmt_s(double s) {
  std::ostringstream o;
  o << s << " s";
  return o.str();
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string service_dir(const DistributedOptions& o) {
  if (!o.service_dir.empty()) return o.service_dir;
  if (const char* env = std::getenv("DESPIN_SERVICE_DIR"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the despin binary's directory (/proc/self/exe): " + ec.message());
  return self.parent_path().string();
}

// Everything the supervisor sees of one pulse, first arrival of each sample only.
struct PulseSlot {
  std::optional<mission::TwinState> state;
  uint64_t pulses_applied = 0;  // twin's count when it published state seq
  std::optional<optimise::AimDecision> aim;
  std::optional<trace::PulseOutput> result;
  bool result_held = false;
  int64_t t_state = -1, t_disturbance = -1, t_aim = -1, t_result = -1;  // arrival [ns]
};

class Supervisor {
  dds::Writer<despin::ScenarioAnnouncement> scenario_out_;   // the run's scenario (latched)
  dds::Writer<despin::RunControl> control_out_;              // START / STOP (latched)
  dds::Reader<despin::TwinState> state_in_;                  // every TwinState: the records' state
  dds::Reader<despin::PointingDisturbance> disturbance_in_;  // arrival times (jitter latency)
  dds::Reader<despin::AimCommand> aim_in_;                   // the records' aim
  dds::Reader<despin::PulseResult> pulse_in_;                // the records' result
  dds::Reader<despin::ServiceStatus> status_in_;             // READY, counters, failures

 public:
  Supervisor(dds::Participant& p, Wakeup& wakeup, const scenario::LoadedScenario& scn,
             const mission::StopRule& stop, const DistributedOptions& options)
      : scenario_out_(p), control_out_(p), state_in_(p), disturbance_in_(p), aim_in_(p),
        pulse_in_(p), status_in_(p), participant_(p), wakeup_(wakeup), scn_(scn), stop_(stop),
        options_(options) {
    target_id_ = scn.proto.target().name().empty() ? scn.proto.name() : scn.proto.target().name();
    const auto notify = [this] { wakeup_.notify(); };
    state_in_.on_data(notify);
    disturbance_in_.on_data(notify);
    aim_in_.on_data(notify);
    pulse_in_.on_data(notify);
    status_in_.on_data(notify);
  }

  DistributedResult run(const mission::ProgressFn& progress) {
    const std::string dir = service_dir(options_);
    for (const auto& name : service_names()) {  // all four exist before any is started
      const fs::path bin = fs::path(dir) / name;
      if (access(bin.c_str(), X_OK) != 0) {
        throw std::runtime_error("service binary " + name + " not found or not executable: " + bin.string() +
                                 " (build it, or set --service-dir / DESPIN_SERVICE_DIR)");
      }
    }
    if (!options_.record_path.empty()) {
      const fs::path rec = fs::path(dir) / "despin-recorder";
      if (access(rec.c_str(), X_OK) != 0) {
        throw std::runtime_error("despin-recorder not found or not executable: " + rec.string() +
                                 " (build it, or run with --no-record)");
      }
    }
    try {
      start_recorder(dir);
      announce();
      start_services(dir);
      wait_until_ready();
      // Once more for the recorder: Cyclone DDS may not take the latched sample that Fast DDS
      // offered before the two had fully matched; the services read only the first.
      if (!options_.record_path.empty()) announce();
      command(despin::RUN_START);
      t_start_ = Clock::now();
      std::cerr << "despin run: services ready on domain " << participant_.domain_id() << ", run started ("
                << stop_.max_pulses << " pulses at most)" << std::endl;
      collect(progress);
      const double wall_s = seconds_since(t_start_);
      stop_services();
      stop_recorder();
      DistributedResult out = result(wall_s);
      if (!options_.record_path.empty()) out.report["recording"] = recording_report();
      return out;
    } catch (...) {
      stop_services();
      stop_recorder();
      throw;
    }
  }

 private:
  void announce() {
    const std::string text = scenario::resolved_text(scn_);
    despin::ScenarioAnnouncement a;
    a.seq(1);
    a.t_s(0.0);
    a.target_id(target_id_);
    a.scenario_text(text);
    a.scenario_hash(dds::scenario_hash(text));
    scenario_out_.write(a);
  }

  void command(despin::RunCommand c) {
    despin::RunControl rc;
    rc.seq(++command_seq_);
    rc.target_id(target_id_);
    rc.command(c);
    control_out_.write(rc);
  }

  // The ground-segment recorder (Cyclone DDS) joins first, as one more observer of every
  // topic: the services wait for its readers too, so nothing of the run escapes the file.
  void start_recorder(const std::string& dir) {
    if (options_.record_path.empty()) return;
    ::setenv("DESPIN_DOMAIN_ID", std::to_string(participant_.domain_id()).c_str(), 1);
    recorder_ = std::make_unique<ChildProcess>("despin-recorder", (fs::path(dir) / "despin-recorder").string(),
                                               std::vector<std::string>{"-o", options_.record_path},
                                               options_.record_path + ".counters.json");
    // The recorder listens before the scenario is announced and the run starts.
    const auto timeout = std::chrono::milliseconds(static_cast<int64_t>(options_.discovery_timeout_s * 1000));
    if (!scenario_out_.wait_for_readers(1, timeout) || !control_out_.wait_for_readers(1, timeout)) {
      throw std::runtime_error("despin-recorder did not subscribe within " + fmt_s(options_.discovery_timeout_s) +
                               (recorder_->running() ? "" : " (it " + recorder_->exit_description() + ")"));
    }
  }

  // After the services have stopped (their writers waited for acknowledgements): SIGINT
  // lets the recorder close its last chunk and write the summary.
  void stop_recorder() {
    if (!recorder_) return;
    recorder_->signal(SIGINT);
    if (!recorder_->wait_exit(std::chrono::milliseconds(15000))) {
      std::cerr << "despin run: despin-recorder did not stop within 15 s; killing it (run "
                   "'despin-recorder recover' on the file)" << std::endl;
      recorder_->signal(SIGKILL);
      recorder_->wait_exit(std::chrono::milliseconds(2000));
    }
    recorder_ok_ = recorder_->exited_cleanly();
    if (!recorder_ok_) {
      std::cerr << "despin run: despin-recorder " << recorder_->exit_description() << std::endl;
    }
    recorder_.reset();
  }

  nlohmann::json recording_report() const {
    nlohmann::json r{{"path", options_.record_path}, {"recorder_exited_cleanly", recorder_ok_}};
    std::ifstream f(options_.record_path + ".counters.json");
    std::string line;
    if (std::getline(f, line)) {
      try {
        r["counters"] = nlohmann::json::parse(line);
      } catch (const std::exception&) {
        r["counters"] = line;
      }
    }
    return r;
  }

  void start_services(const std::string& dir) {
    const std::vector<std::string> common = {
        "--domain", std::to_string(participant_.domain_id()),
        "--dds-profile", participant_.profile_file().path,
        "--target-id", target_id_,
        "--observers", options_.record_path.empty() ? "1" : "2",
        "--discovery-timeout", std::to_string(options_.discovery_timeout_s),
        "--scenario-timeout", std::to_string(options_.discovery_timeout_s),
        "--rt-priority", std::to_string(options_.rt_priority)};
    for (const auto& name : service_names()) {
      children_.push_back(std::make_unique<ChildProcess>(name, (fs::path(dir) / name).string(), common));
    }
    if (!options_.pid_file.empty()) {
      std::ofstream f(options_.pid_file, std::ios::trunc);
      for (const auto& c : children_) f << c->name() << ' ' << c->pid() << '\n';
      if (!f) throw std::runtime_error("cannot write the pid file " + options_.pid_file);
    }
  }

  // A child that ended during the run: an error naming it, unless a replacement may come.
  void check_children() {
    if (wakeup_.stop_requested()) throw Interrupted("interrupted at seq " + std::to_string(last_seq_) + "; services stopped");
    if (recorder_ && !recorder_->running()) {
      throw std::runtime_error("despin-recorder (pid " + std::to_string(recorder_->pid()) + ") " +
                               recorder_->exit_description() + "; the services were stopped");
    }
    for (auto it = children_.begin(); it != children_.end();) {
      if ((*it)->running()) {
        ++it;
        continue;
      }
      const std::string what = (*it)->name() + " (pid " + std::to_string((*it)->pid()) + ") " +
                               (*it)->exit_description();
      if (options_.replace_grace_s <= 0.0 || !started_) {
        throw std::runtime_error(what + (started_ ? " during the run at seq " + std::to_string(last_seq_)
                                                  : " before it was ready") +
                                 "; the other services were stopped");
      }
      std::cerr << "despin run: " << what << " at seq " << last_seq_ << "; waiting up to "
                << options_.replace_grace_s << " s for a replacement" << std::endl;
      dead_.push_back(what);
      it = children_.erase(it);
    }
  }

  void take_status() {
    for (const auto& s : status_in_.take_all()) {
      if (!s.target_id().empty() && s.target_id() != target_id_) continue;
      status_[s.service_name()] = s;
    }
  }

  void wait_until_ready() {
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(options_.discovery_timeout_s));
    for (;;) {
      const uint64_t gen = wakeup_.generation();
      if (wakeup_.stop_requested()) throw Interrupted("interrupted before the run started; services stopped");
      check_children();
      take_status();
      std::string waiting;
      for (const auto& name : service_names()) {
        auto it = status_.find(name);
        const bool ready = it != status_.end() && it->second.state() != despin::SERVICE_STARTING &&
                           it->second.state() != despin::SERVICE_FAILED;
        if (!ready) {
          waiting += (waiting.empty() ? "" : "; ") + name +
                     (it == status_.end() ? std::string(" (no heartbeat)") : " (" + it->second.detail() + ")");
        }
      }
      const bool matched = state_in_.status().matched_writers >= 1 && disturbance_in_.status().matched_writers >= 1 &&
                           aim_in_.status().matched_writers >= 1 && pulse_in_.status().matched_writers >= 1;
      if (waiting.empty() && matched) return;
      if (Clock::now() >= deadline) {
        throw std::runtime_error("services not ready after " + fmt_s(options_.discovery_timeout_s) + ": " + (waiting.empty() ? "supervisor readers not matched" : waiting));
      }
      wakeup_.wait(gen, Clock::now() + std::chrono::milliseconds(50));
    }
  }

  PulseSlot& slot(uint64_t seq) {
    if (seq >= slots_.size()) {
      if (seq > stop_.max_pulses + 1) throw std::runtime_error("sample with seq " + std::to_string(seq) +
                                                               " beyond the run's " + std::to_string(stop_.max_pulses) + " pulses");
      slots_.resize(seq + 1);
    }
    return slots_[seq];
  }

  int64_t now_ns() const {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t_start_).count();
  }

  bool take_samples() {
    bool any = false;
    while (auto s = state_in_.take()) {
      any = true;
      if (s->target_id() != target_id_) continue;
      PulseSlot& p = slot(s->seq());
      if (p.state) continue;  // a repeat
      p.t_state = now_ns();
      p.state = from_wire(*s);
      p.pulses_applied = s->pulses_applied();
      if (s->end_of_run()) end_seq_ = s->seq();
      if (s->seq() >= last_seq_) {
        last_seq_ = s->seq();
        last_progress_ = Clock::now();
      }
    }
    while (auto d = disturbance_in_.take()) {
      any = true;
      if (d->target_id() != target_id_) continue;
      PulseSlot& p = slot(d->seq());
      if (p.t_disturbance < 0) p.t_disturbance = now_ns();
    }
    while (auto a = aim_in_.take()) {
      any = true;
      if (a->target_id() != target_id_) continue;
      PulseSlot& p = slot(a->seq());
      if (p.aim) continue;
      p.t_aim = now_ns();
      p.aim = from_wire(*a);
    }
    while (auto r = pulse_in_.take()) {
      any = true;
      if (r->target_id() != target_id_) continue;
      PulseSlot& p = slot(r->seq());
      if (p.result) continue;
      p.t_result = now_ns();
      p.result = from_wire(*r);
      p.result_held = r->held();
    }
    return any;
  }

  bool complete() const {
    if (!end_seq_) return false;
    for (uint64_t k = 0; k <= *end_seq_; ++k) {
      if (k >= slots_.size() || !slots_[k].state) return false;
      if (k < *end_seq_ && lockstep() && (!slots_[k].aim || !slots_[k].result)) return false;
    }
    return true;
  }

  bool lockstep() const { return scn_.proto.run().pacing() == scenario::PACING_LOCKSTEP; }

  void collect(const mission::ProgressFn& progress) {
    started_ = true;
    last_progress_ = Clock::now();
    std::optional<Clock::time_point> end_seen;
    uint64_t reported = 0;
    while (!complete()) {
      const uint64_t gen = wakeup_.generation();
      if (wakeup_.stop_requested()) {
        throw Interrupted("interrupted at seq " + std::to_string(last_seq_) + "; services stopped");
      }
      check_children();
      take_status();
      const bool any = take_samples();
      if (progress && last_seq_ > reported) {
        reported = last_seq_;
        progress(last_seq_, stop_.max_pulses);
      }
      if (end_seq_ && !end_seen) end_seen = Clock::now();
      if (end_seen && seconds_since(*end_seen) > (lockstep() ? 10.0 : 2.0)) {
        if (lockstep()) throw std::runtime_error("pulse-cycle samples lost: " + missing_description());
        break;  // real time: what did not arrive is a held pulse
      }
      const double quiet = seconds_since(last_progress_);
      if (!dead_.empty() && quiet > options_.replace_grace_s) {
        throw std::runtime_error(dead_.front() + "; no replacement within " +
                                 fmt_s(options_.replace_grace_s) + "; the other services were stopped");
      }
      if (quiet > options_.stall_timeout_s) {
        throw std::runtime_error("no pulse for " + fmt_s(options_.stall_timeout_s) + " at seq " +
                                 std::to_string(last_seq_) + " (" + missing_description() + ")");
      }
      if (!any) wakeup_.wait(gen, Clock::now() + std::chrono::milliseconds(50));
    }
    if (progress) progress(*end_seq_, stop_.max_pulses);
  }

  std::string missing_description() const {
    for (uint64_t k = 0; k < slots_.size(); ++k) {
      const PulseSlot& p = slots_[k];
      if (!p.state) return "TwinState " + std::to_string(k) + " missing";
      if (end_seq_ && k == *end_seq_) break;
      if (!p.aim) return "AimCommand " + std::to_string(k) + " missing";
      if (!p.result) return "PulseResult " + std::to_string(k) + " missing";
    }
    return "waiting for TwinState " + std::to_string(slots_.size());
  }

  void stop_services() {
    if (children_.empty()) return;
    std::vector<ChildProcess*> running;  // those that end now: report an unclean exit
    for (auto& c : children_) {
      if (c->running()) running.push_back(c.get());
    }
    try {
      command(despin::RUN_STOP);
    } catch (const std::exception& e) {
      std::cerr << "despin run: RunControl STOP: " << e.what() << std::endl;
    }
    const auto wait_all = [&](std::chrono::milliseconds t) {
      const auto until = Clock::now() + t;
      for (auto& c : children_) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
        c->wait_exit(std::max(left, std::chrono::milliseconds(0)));
      }
    };
    wait_all(std::chrono::milliseconds(5000));
    for (auto& c : children_) c->signal(SIGTERM);
    wait_all(std::chrono::milliseconds(3000));
    for (auto& c : children_) {
      if (c->running()) {
        std::cerr << "despin run: " << c->name() << " ignored STOP and SIGTERM; killing it" << std::endl;
        c->signal(SIGKILL);
      }
    }
    wait_all(std::chrono::milliseconds(2000));
    for (ChildProcess* c : running) {
      if (!c->running() && !c->exited_cleanly() && started_) {
        std::cerr << "despin run: " << c->name() << " " << c->exit_description() << " while stopping" << std::endl;
      }
    }
    take_status();      // the services' last heartbeats (final counters)
    children_.clear();  // reaps (SIGKILL for anything still there)
  }

  DistributedResult result(double wall_s) {
    DistributedResult out;
    const uint64_t n = *end_seq_;
    out.records.reserve(n);
    uint64_t misses = 0;
    std::vector<double> jitter_ms, aim_ms, tracer_ms, twin_ms, cycle_ms;
    const auto ms = [](int64_t a, int64_t b) { return static_cast<double>(b - a) * 1e-6; };
    for (uint64_t k = 0; k < n; ++k) {
      const PulseSlot& p = slots_[k];
      const PulseSlot& next = slots_[k + 1];
      if (!p.state || !next.state) throw std::runtime_error("TwinState " + std::to_string(p.state ? k + 1 : k) + " lost");
      const bool applied = next.pulses_applied > p.pulses_applied;
      optimise::AimDecision aim;  // default: hold fire (no AimCommand arrived in time)
      if (p.aim) aim = *p.aim;
      const trace::PulseOutput* r = (applied && p.result && !p.result_held) ? &*p.result : nullptr;
      if (!applied) ++misses;
      if (lockstep() && !applied) throw std::runtime_error("lockstep twin skipped pulse " + std::to_string(k));
      out.records.push_back(mission::make_record(*p.state, aim, r));
      if (p.t_disturbance >= 0) jitter_ms.push_back(ms(p.t_state, p.t_disturbance));
      if (p.t_aim >= 0) aim_ms.push_back(ms(p.t_state, p.t_aim));
      if (p.t_result >= 0) {
        const int64_t inputs = std::max({p.t_state, p.t_aim, p.t_disturbance});
        tracer_ms.push_back(ms(inputs, p.t_result));
        cycle_ms.push_back(ms(p.t_state, p.t_result));
        if (next.t_state >= 0) twin_ms.push_back(ms(p.t_result, next.t_state));
      }
    }
    mission::SummaryInputs& in = out.summary_inputs;
    in.initial_omega_BN_B_rad_s = slots_[0].state->omega_BN_B_rad_s;
    in.initial_L_N_kgm2_s = slots_[0].state->L_N_kgm2_s;
    in.final_omega_BN_B_rad_s = slots_[n].state->omega_BN_B_rad_s;
    in.final_L_N_kgm2_s = slots_[n].state->L_N_kgm2_s;
    in.rep_rate_hz = scn_.rep_rate_hz;
    in.efficiency_total = scn_.efficiency_total;
    in.capture_rate_rad_s = stop_.capture_rate_rad_s;

    const auto pacing = scn_.proto.run().pacing();
    nlohmann::json services = nlohmann::json::object();
    for (const auto& [name, s] : status_) {
      services[name] = {{"samples_in", s.samples_in()}, {"samples_out", s.samples_out()},
                        {"deadline_misses", s.deadline_misses()}, {"liveliness_lost", s.liveliness_lost()}};
    }
    out.report = {
        {"pacing", pacing == scenario::PACING_LOCKSTEP ? "lockstep"
                   : pacing == scenario::PACING_REALTIME ? "realtime" : "scaled"},
        {"domain_id", participant_.domain_id()},
        {"pulses", n},
        {"wall_time_s", wall_s},
        {"pulses_per_s", wall_s > 0 ? static_cast<double>(n) / wall_s : 0.0},
        {"deadline_misses", misses},
        {"services_replaced", dead_.size()},
        {"latency_ms", {{"state_to_disturbance", to_json(latency_figures(jitter_ms))},
                        {"state_to_aim", to_json(latency_figures(aim_ms))},
                        {"inputs_to_result", to_json(latency_figures(tracer_ms))},
                        {"result_to_next_state", to_json(latency_figures(twin_ms))},
                        {"state_to_result", to_json(latency_figures(cycle_ms))}}},
        {"services", services}};
    return out;
  }

  dds::Participant& participant_;
  Wakeup& wakeup_;
  const scenario::LoadedScenario& scn_;
  mission::StopRule stop_;
  DistributedOptions options_;
  std::string target_id_;
  uint64_t command_seq_ = 0;
  std::vector<std::unique_ptr<ChildProcess>> children_;
  std::unique_ptr<ChildProcess> recorder_;  // despin-recorder, when recording
  bool recorder_ok_ = false;
  std::vector<std::string> dead_;
  std::map<std::string, despin::ServiceStatus> status_;
  std::vector<PulseSlot> slots_;
  std::optional<uint64_t> end_seq_;
  uint64_t last_seq_ = 0;
  bool started_ = false;
  Clock::time_point t_start_ = Clock::now(), last_progress_ = Clock::now();
};

}  // namespace

const std::vector<std::string>& service_names() {
  static const std::vector<std::string> names = {"despin-twin", "despin-jitter", "despin-optimiser",
                                                 "despin-tracer"};
  return names;
}

DistributedResult run_distributed(const scenario::LoadedScenario& scn, const mission::StopRule& stop,
                                  const DistributedOptions& options, const mission::ProgressFn& progress) {
  set_rt_priority(options.rt_priority, "despin run");
  Wakeup wakeup;
  StopSignals signals([&](int) { wakeup.request_stop(); });  // before any DDS thread exists
  dds::ParticipantOptions po;
  po.profile_file = options.dds_profile;
  po.domain_id = options.domain_id;
  po.name = "despin-supervisor";
  dds::Participant participant(po);
  Supervisor supervisor(participant, wakeup, scn, stop, options);
  return supervisor.run(progress);
}

}  // namespace despin::services
