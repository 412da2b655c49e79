#include "twin_service.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <thread>

#include "mission/estimation/estimate_figures.hpp"
#include "mission/estimation/estimator_config.hpp"
#include "wire/measurement_wire.hpp"
#include "wire/sample_checks.hpp"
#include "wire/wire_convert.hpp"

namespace despin::services {

const char* const TwinService::kHelp = R"(despin-twin: twin propagator of the de-spin pulse cycle (docs/architecture.md).

Publishes TwinState k (attitude, angular velocity and momentum just before pulse k), waits for
PulseResult k from despin-tracer, applies its angular impulse, propagates torque-free to pulse
k+1 and publishes TwinState k+1. It knows the run's stop rule and flags the last state
end_of_run. Pacing comes from the scenario's run.pacing: lockstep waits for every PulseResult
(deterministic); realtime / scaled publish on the wall clock at f_rep (x time_scale), and a
PulseResult that is late or missing at the next slot is a counted deadline miss applied as a
held pulse (zero impulse). Peers' heartbeats (ServiceStatus) are watched: a vanished service
is reported; in lockstep the run waits for a replacement and republishes the current state
when one appears.)";

void TwinService::add_flags(CLI::App& app, Options& options) {
  app.add_option("--peer-timeout", options.peer_timeout_s,
                 "seconds without a heartbeat after which a peer counts as vanished")
      ->check(CLI::PositiveNumber);
  app.add_option("--checkpoint", options.checkpoint_path,
                 "file of the last applied state (written before every TwinState); a twin started "
                 "with the file of its run resumes from it (docs/faults.md)");
  app.add_option("--forecast-interval", options.forecast_interval_s,
                 "mission seconds between MissionForecast samples (one is also published after each "
                 "state with accepted resynchronisation measurements; docs/forecast.md)")
      ->check(CLI::PositiveNumber);
  app.add_option("--resend-after", options.resend_after_s,
                 "lockstep: republish TwinState k when PulseResult k is this many seconds late")
      ->check(CLI::PositiveNumber);
}

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

TwinService::TwinService(dds::Participant& participant, ServiceShell& shell,
                         const scenario::LoadedScenario& scn, TwinOptions options)
    // MissionForecast's readers are the console and the recorder (Cyclone: they acknowledge on a
    // heartbeat), and the twin waits for them at its stop: with the profile's 100 ms heartbeat
    // the end-of-run forecast held the twin's exit up to 0.1 s
    // (docs/console-performance-log.md, "Session 8, in short").
    : state_out_(participant),
      forecast_out_(participant, dds::topic_name<despin::MissionForecast>(), dds::profile_name<despin::MissionForecast>(),
                    dds::kPromptAckHeartbeat),
      pulse_in_(participant), peers_in_(participant),
      shell_(shell), options_(options), model_(scn), core_(mission::twin_config(scn, model_)),
      stop_(mission::stop_rule(scn)), forecaster_({stop_.capture_rate_rad_s, scn.rep_rate_hz}),
      scenario_hash_(scn.hash), peer_names_(shell.heartbeat_peers()) {
  counters_.rejected.set_who(kName);
  shell_.accept_topology_writers(pulse_in_);  // the tracer's PulseResults only
  pulse_in_.on_data([this] { shell_.wakeup().notify(); });
  peers_in_.on_data([this] { shell_.wakeup().notify(); });
  if (mission::resync_policy(scn) != mission::ResyncPolicy::kNone) {
    estimator_.emplace(mission::estimator_config(scn, model_));
    measurements_in_.emplace(participant);
    measurements_in_->on_data([this] { shell_.wakeup().notify(); });
  }
  const auto pacing = scn.proto.run().pacing();
  if (pacing != scenario::PACING_LOCKSTEP) {
    pacing_ = Pacing::kRealtime;
    const double scale = pacing == scenario::PACING_SCALED ? scn.proto.run().time_scale() : 1.0;
    if (!(scale > 0.0)) throw std::invalid_argument("run.time_scale must be > 0");
    period_s_ = 1.0 / (scn.rep_rate_hz * scale);
    slot_misses_ = SlotMisses(period_s_);
  }
  if (estimator_ && !options_.checkpoint_path.empty() && pacing_ != Pacing::kLockstep)
    throw std::invalid_argument("--checkpoint: a closed-loop twin (resync policy != none) resumes only in "
                                "lockstep pacing, where its journal replays exactly (docs/faults.md)");
  gated_ = estimator_ && pacing_ == Pacing::kLockstep &&
           std::find(peer_names_.begin(), peer_names_.end(), "despin-plant") != peer_names_.end();
}

despin::ServiceState TwinService::service_state() const {
  if (shell_.paused() || (pacing_ == Pacing::kLockstep && vanished_ > 0)) return despin::SERVICE_PAUSED;
  return despin::SERVICE_RUNNING;
}

mission::TwinState TwinService::current() const {
  return estimator_ ? estimator_->twin_state() : core_.state();
}

void TwinService::write_checkpoint() const {
  const mission::TwinState s = core_.state();
  write_twin_checkpoint(options_.checkpoint_path, {shell_.target_id(), scenario_hash_, s.seq, s.q_BN,
                                                   s.omega_BN_B_rad_s, pulses_applied_});
}

void TwinService::resume_from_checkpoint() {
  const auto c = read_twin_checkpoint(options_.checkpoint_path);
  if (!c) return;
  if (c->target_id != shell_.target_id() || c->scenario_hash != scenario_hash_) {
    std::cerr << shell_.name() << ": " << options_.checkpoint_path << " belongs to another run (target "
              << c->target_id << "); starting from the scenario's initial state" << std::endl;
    return;
  }
  core_.restore(c->seq, c->q_BN, c->omega_BN_B_rad_s);
  pulses_applied_ = c->pulses_applied;
  std::cerr << shell_.name() << ": resuming from " << options_.checkpoint_path << " at seq " << c->seq
            << " (" << c->pulses_applied << " pulses applied)" << std::endl;
}

void TwinService::publish_state(bool repeat) {
  if (repeat) {  // the last state again, as it was (its hold flag as now)
    if (counters_.samples_out == 0) return;
    last_state_.hold(shell_.paused());
    state_out_.write(last_state_);
    last_publish_ = Clock::now();
    return;
  }
  const mission::TwinState s = current();
  // The state is applied once it is on disk, before anyone can act on it (closed loop: the
  // journal, publish_next_state).
  if (!estimator_ && !options_.checkpoint_path.empty()) write_checkpoint();
  despin::TwinState w = to_wire(s, shell_.target_id());
  if (estimator_) {
    const mission::EstimateFigures e = mission::estimate_figures(estimator_->estimate());
    w.coupling_scale(e.coupling_scale);
    w.coupling_scale_sigma(e.coupling_scale_sigma);
    w.omega_sigma_rad_s(e.omega_sigma_rad_s);
  }
  w.hold(shell_.paused());
  w.measurements(repeat ? last_measurements_ : measurements_since_state_);
  if (!repeat) {
    last_measurements_ = measurements_since_state_;
    measurements_since_state_ = 0;
    end_of_run_ = s.seq >= stop_.max_pulses ||
                  (stop_.until_capture && s.omega_BN_B_rad_s.norm() < stop_.capture_rate_rad_s);
  }
  w.pulses_applied(pulses_applied_);
  w.rotational_energy_J(0.5 * s.omega_BN_B_rad_s.dot(core_.config().inertia_B_kgm2 * s.omega_BN_B_rad_s));
  w.capture_reached(s.omega_BN_B_rad_s.norm() < stop_.capture_rate_rad_s);
  w.end_of_run(end_of_run_);
  last_state_ = w;
  if (!replaying_) state_out_.write(w);
  ++counters_.samples_out;
  counters_.last_seq = s.seq;
  counters_.t_s = s.t_s;
  last_publish_ = Clock::now();
  if (!repeat) publish_forecast(s);
}

void TwinService::publish_forecast(const mission::TwinState& s) {
  double k = 1.0, sigma_k = 0.0;
  uint64_t accepted = 0;
  if (estimator_) {
    const mission::EstimateFigures e = mission::estimate_figures(estimator_->estimate());
    k = e.coupling_scale;
    sigma_k = e.coupling_scale_sigma;
    accepted = estimator_->counters().accepted;
  }
  const bool due = last_forecast_t_s_ < 0.0 || s.t_s - last_forecast_t_s_ >= options_.forecast_interval_s ||
                   accepted > forecast_accepted_ || end_of_run_;
  if (!due) return;
  last_forecast_t_s_ = s.t_s;
  forecast_accepted_ = accepted;
  const mission::MissionForecastFigures f = forecaster_.forecast(s, k, sigma_k);
  despin::MissionForecast w;
  w.seq(f.seq);
  w.t_s(f.t_s);
  w.target_id(shell_.target_id());
  w.valid(f.valid);
  w.captured(f.captured);
  w.capture_time_s(f.capture_time_s);
  w.capture_time_sigma_s(f.capture_time_sigma_s);
  w.time_to_capture_s(f.time_to_capture_s);
  w.energy_to_capture_J(f.energy_to_capture_J);
  w.despin_rate_kgm2_s2(f.despin_rate_kgm2_s2);
  w.coupling_scale(f.coupling_scale);
  w.coupling_scale_sigma(f.coupling_scale_sigma);
  w.model_error(f.model_error);
  w.L_kgm2_s(f.L_kgm2_s);
  w.capture_L_kgm2_s(f.capture_L_kgm2_s);
  w.accepted_measurements(static_cast<uint32_t>(accepted));
  if (!replaying_) forecast_out_.write(w);
}

void TwinService::apply(const despin::PulseResult* r) {
  if (journal_ && !replaying_) journal_applied(r);  // on disk before it is applied
  if (r != nullptr && !r->held()) {
    const auto& d = r->delta_L_N_kgm2_s();
    forecaster_.add_pulse(current(), Vec3(d[0], d[1], d[2]), r->energy_fired_J());
    // With an estimator the tracer's ΔL (traced on the twin's state) is the prediction it
    // scales by k̂.
    if (estimator_) estimator_->step(Vec3(d[0], d[1], d[2]));
    else core_.step(Vec3(d[0], d[1], d[2]));
  } else if (estimator_) {
    forecaster_.add_pulse(current(), Vec3::Zero(), 0.0);
    estimator_->step(Vec3::Zero());
  } else {
    forecaster_.add_pulse(current(), Vec3::Zero(), 0.0);
    core_.step(Vec3::Zero());
  }
  if (r != nullptr) ++pulses_applied_;
}

void TwinService::check_peers() {
  const auto now = Clock::now();
  const auto timeout = std::chrono::duration<double>(options_.peer_timeout_s);
  // A gap in this loop longer than half the timeout means the twin itself did not run (it was
  // frozen by SIGSTOP, or starved): the peers' silence over that gap is ours, not theirs, and
  // their queued heartbeats may not have been delivered yet. Judge them from now on.
  if (last_peer_check_ != Clock::time_point{} && now - last_peer_check_ > timeout / 2) {
    std::cerr << shell_.name() << ": own loop stalled for "
              << std::chrono::duration<double>(now - last_peer_check_).count()
              << " s (frozen or starved) at seq " << current().seq
              << "; peers' heartbeats are judged from now" << std::endl;
    for (auto& [name, p] : peers_) p.last_beat = now;
  }
  last_peer_check_ = now;
  for (const auto& st : peers_in_.take_all()) {
    if (st.service_name() == shell_.name()) continue;
    if (!st.target_id().empty() && st.target_id() != shell_.target_id()) continue;
    Peer& p = peers_[st.service_name()];
    p.last_beat = now;
    if (p.vanished) {
      p.vanished = false;
      --vanished_;
      std::cerr << shell_.name() << ": " << st.service_name() << " is back (" << st.detail()
                << "); continuing at seq " << current().seq << std::endl;
    }
  }
  for (const std::string& name : peer_names_) {
    auto it = peers_.find(name);
    if (it == peers_.end() || it->second.vanished) continue;
    if (now - it->second.last_beat > timeout) {
      it->second.vanished = true;
      ++vanished_;
      ++counters_.liveliness_lost;
      std::cerr << shell_.name() << ": " << name << " vanished (no heartbeat for "
                << options_.peer_timeout_s << " s) at seq " << current().seq
                << (pacing_ == Pacing::kLockstep ? "; lockstep run paused until a replacement appears"
                                                 : "; pulses are held and counted as deadline misses")
                << std::endl;
    }
  }
}

void TwinService::housekeeping() {
  shell_.poll_control();
  check_peers();
  // A reader that matched late (a restarted tracer, the supervisor) missed the volatile
  // TwinState k: publish it again. Consumers treat a repeated seq as a repeat.
  const int readers = state_out_.status().matched_readers;
  const int tracers = pulse_in_.status().alive_writers;
  if (!end_of_run_ && counters_.samples_out > 0 &&
      (readers > last_state_readers_ || tracers > last_alive_tracers_)) {
    publish_state(true);
  }
  last_state_readers_ = readers;
  last_alive_tracers_ = tracers;
  std::string detail;
  for (const auto& [name, p] : peers_) {
    if (p.vanished) detail += (detail.empty() ? "vanished: " : ", ") + name;
  }
  shell_.beat(service_state(), counters_, detail);
}

int TwinService::run() {
  if (!shell_.wait_until_ready([&] {
        return first_missing({shell_.missing_readers(state_out_), shell_.missing_writers(pulse_in_),
                              measurements_in_ ? shell_.missing_writers(*measurements_in_) : std::string()});
      })) {
    return 0;
  }
  if (!shell_.wait_for_start(counters_)) return 0;
  last_state_readers_ = state_out_.status().matched_readers;
  last_alive_tracers_ = pulse_in_.status().alive_writers;

  if (estimator_ && !options_.checkpoint_path.empty()) {
    resume_from_journal();  // publishes or waits, as the dead twin would have
  } else {
    if (!options_.checkpoint_path.empty()) resume_from_checkpoint();
    state_pending_ = !publish_next_state();
  }
  auto slot_end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                     std::chrono::duration<double>(period_s_));
  std::optional<despin::PulseResult> result;  // PulseResult of the current seq, when arrived
  while (!shell_.stopping()) {
    const uint64_t gen = shell_.wakeup().generation();
    housekeeping();
    if (end_of_run_) {
      shell_.wakeup().wait(gen, Clock::now() + std::chrono::milliseconds(100));
      continue;
    }
    take_measurements();
    const uint64_t k = current().seq;
    const auto pulse_check = [&](const despin::PulseResult& r) -> Rejection {
      if (Rejection bad = check_pulse(r, shell_.target_id())) return bad;  // content first, even of a repeat
      if (r.seq() < k) return "";  // a repeat, or late (real time)
      return check_pulse(r, shell_.target_id(), {k, k});
    };
    while (auto r = take_valid(pulse_in_, counters_.rejected, pulse_check)) {
      ++counters_.samples_in;
      if (!result) result = std::move(r);
    }
    const auto now = Clock::now();
    if (shell_.paused()) {
      slot_end = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s_));
      shell_.wakeup().wait(gen, now + std::chrono::milliseconds(50));
      continue;
    }
    if (pacing_ == Pacing::kLockstep) {
      if (state_pending_ && publish_next_state()) {
        state_pending_ = false;
        continue;
      }
      if (!state_pending_ && result) {
        apply(&*result);
        result.reset();
        state_pending_ = !publish_next_state();
        continue;
      }
      if (now - last_publish_ > std::chrono::duration<double>(options_.resend_after_s)) {
        publish_state(true);  // a consumer may have missed it (restart): ask again
      }
      shell_.wakeup().wait(gen, now + std::chrono::milliseconds(50));
      continue;
    }
    // Real time: pulse k's slot ends at slot_end; whatever arrived by then is applied.
    if (now >= slot_end) {
      if (!result) ++counters_.deadline_misses;
      slot_misses_.slot_checked(k, std::chrono::duration<double>(now - slot_end).count(), !result);
      apply(result ? &*result : nullptr);
      result.reset();
      publish_state(false);
      slot_misses_.state_published(k + 1, std::chrono::duration<double>(Clock::now() - slot_end).count());
      slot_end += std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s_));
      continue;
    }
    shell_.wakeup().wait(gen, std::min(slot_end, now + std::chrono::milliseconds(50)));
  }
  if (estimator_) {
    const auto& c = estimator_->counters();
    const auto e = estimator_->estimate();
    std::cerr << shell_.name() << ": resync: " << c.accepted << " measurements accepted, " << c.rejected
              << " rejected (gate), " << c.late << " late, " << c.too_old << " too old; k = "
              << e.coupling_scale << " +- " << std::sqrt(e.P(6, 6)) << " at seq " << e.seq << std::endl;
  }
  if (const std::string m = slot_misses_.summary(); !m.empty()) std::cerr << shell_.name() << ": " << m << std::endl;
  shell_.beat(despin::SERVICE_STOPPING, counters_, {}, true);
  // The last samples reach every reader, within 5 s for both writers together: after a
  // supervisor's kill -9 its TwinState reader stays matched until its participant's lease ends
  // and never answers, so two waits of 5 s each made the twin's stop take 10 s (docs/faults.md).
  const auto ack_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  state_out_.wait_for_acknowledgments_until(ack_deadline);
  forecast_out_.wait_for_acknowledgments_until(ack_deadline);
  return 0;
}

}  // namespace despin::services
