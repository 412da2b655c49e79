#include "run_monitor.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <thread>
#include <type_traits>

#include "dds/scenario_hash.hpp"
#include "lost_aims.hpp"

#include "wire/plant_truth_wire.hpp"
#include "wire/recorded_samples.hpp"
#include "wire/sample_checks.hpp"
#include "wire/wire_convert.hpp"

namespace despin::services {

namespace {
using Clock = std::chrono::steady_clock;

template <class T>
void grow_to(std::vector<std::optional<T>>& v, uint64_t seq) {
  if (seq >= v.size()) v.resize(seq + 1);
}

// The supervisor's judge of a pulse-cycle sample, live and from the recording: a sample
// numbered past the run's last pulse is no sample of this run (a forging or faulty peer:
// test_validation.sh's answers the last TwinState k with an AimCommand k + 1), refused as the
// services refuse it rather than the run's end; then the topic's content check.
template <class T>
Rejection of_this_run(const T& x, uint64_t max_seq, const std::string& target_id) {
  if (x.seq() > max_seq) return Rejection("unexpected_seq");
  if constexpr (std::is_same_v<T, despin::TwinState>) return check_twin_state(x, target_id);
  if constexpr (std::is_same_v<T, despin::PointingDisturbance>) return check_disturbance(x, target_id);
  if constexpr (std::is_same_v<T, despin::AimCommand>) return check_aim(x, target_id);
  if constexpr (std::is_same_v<T, despin::PulseResult>) return check_pulse(x, target_id);
  if constexpr (std::is_same_v<T, despin::PlantTruth>) return check_plant_truth(x, target_id);
}
}  // namespace

RunMonitor::RunMonitor(dds::Participant& p, Wakeup& wakeup, const scenario::LoadedScenario& scn,
                       uint64_t max_pulses, topology::RunSet run)
    // Every command and announcement waits for its readers' acknowledgements (command()): with
    // the profile's heartbeat STOP's wait took 0.10 s in every traced light run with the console
    // (docs/console.md, session 11).
    : scenario_out_(p, dds::topic_name<despin::ScenarioAnnouncement>(), dds::profile_name<despin::ScenarioAnnouncement>(),
                    dds::kPromptAckHeartbeat),
      control_out_(p, dds::topic_name<despin::RunControl>(), dds::profile_name<despin::RunControl>(), dds::kPromptAckHeartbeat),
      state_in_(p), disturbance_in_(p), aim_in_(p), pulse_in_(p),
      status_in_(p), operator_in_(p), wakeup_(wakeup), scn_(scn), run_(run),
      join_({.lockstep = scn.proto.run().pacing() == scenario::PACING_LOCKSTEP, .max_seq = max_pulses + 1}),
      truth_join_({.lockstep = true, .max_seq = max_pulses + 1}) {
  max_seq_ = max_pulses + 1;
  target_id_ = scn.proto.target().name().empty() ? scn.proto.name() : scn.proto.target().name();
  if (run_.closed_loop) truth_in_.emplace(p);
  // Real time: the per-seq tables never grow inside a slot (a reallocation copies the run so
  // far; docs/hil.md, 100 Hz): room for the run's pulses, at most 2^18 (43 min at 100 Hz).
  // Address space only; pages are touched as slots fill.
  if (scn.proto.run().pacing() != scenario::PACING_LOCKSTEP) {
    const uint64_t n = std::min<uint64_t>(max_pulses + 2, uint64_t{1} << 18);
    join_.reserve(n);
    arrivals_.reserve(n);
    if (run_.closed_loop) {
      truth_join_.reserve(n);
      twin_side_.reserve(n);
      truth_states_.reserve(n);
    }
  }
  // Every sample of the run only from its publisher in the topology.
  accept_topology_writers(state_in_);
  accept_topology_writers(disturbance_in_);
  accept_topology_writers(aim_in_);
  accept_topology_writers(pulse_in_);
  accept_topology_writers(status_in_);
  if (truth_in_) accept_topology_writers(*truth_in_);
  accept_topology_writers(operator_in_);  // its own commands come back too: skipped below
  const auto notify = [this] { wakeup_.notify(); };
  state_in_.on_data(notify);
  disturbance_in_.on_data(notify);
  aim_in_.on_data(notify);
  pulse_in_.on_data(notify);
  status_in_.on_data(notify);
  if (truth_in_) truth_in_->on_data(notify);
  operator_in_.on_data(notify);
}

void RunMonitor::announce() {
  const std::string text = scenario::resolved_text(scn_);
  despin::ScenarioAnnouncement a;
  a.seq(1);
  a.t_s(0.0);
  a.target_id(target_id_);
  a.scenario_text(text);
  a.scenario_hash(dds::scenario_hash(text));
  // The second announcement (for the recorder) replaces the first only once every matched
  // reader has it, as for commands below.
  if (announced_) scenario_out_.wait_for_acknowledgments(std::chrono::seconds(3));
  scenario_out_.write(a);
  announced_ = true;
}

void RunMonitor::command(despin::RunCommand c) {
  // The writer keeps the last command only (a late joiner gets the run's state): before it
  // replaces one, every matched reader has acknowledged it, so none misses a command that a
  // slow secure match delayed (START overwritten by STOP before the recorder had it,
  // docs/security.md). Bounded: a reader whose process died must not hold the run.
  // STOP, the last one, is waited for after it is written (the recorder stops next).
  constexpr auto kAckWait = std::chrono::seconds(3);
  if (command_seq_ > 0) control_out_.wait_for_acknowledgments(kAckWait);
  despin::RunControl rc;
  rc.seq(++command_seq_);
  rc.target_id(target_id_);
  rc.command(c);
  control_out_.write(rc);
  if (c == despin::RUN_STOP) control_out_.wait_for_acknowledgments(kAckWait);
}

namespace {
template <class W>
bool matched_by(const W& w, const std::string& name) {
  const auto names = w.matched_reader_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}
}  // namespace

bool RunMonitor::wait_for_recorder(std::chrono::milliseconds timeout) {
  // The recorder's own readers, not just any: in a secure run the services' readers are matched
  // long before (the recorder joins last), and the first START went out before the recorder
  // had matched this writer.
  const auto until = Clock::now() + timeout;
  while (!(matched_by(scenario_out_, "despin-recorder") && matched_by(control_out_, "despin-recorder"))) {
    if (Clock::now() >= until || wakeup_.stop_requested()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

namespace {
int matches_ever(const eprosima::fastdds::dds::DataWriter& w) {
  eprosima::fastdds::dds::PublicationMatchedStatus st;
  const_cast<eprosima::fastdds::dds::DataWriter&>(w).get_publication_matched_status(st);
  return st.total_count;  // grows with every reader matched, never falls when one leaves
}
}  // namespace

RunMonitor::LatchedMatches RunMonitor::latched_matches() const {
  return {matches_ever(scenario_out_.native()), matches_ever(control_out_.native())};
}

bool RunMonitor::wait_for_new_recorder(const LatchedMatches& before, std::chrono::milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  for (;;) {
    const LatchedMatches now = latched_matches();
    if (now.scenario > before.scenario && now.control > before.control) return true;
    if (Clock::now() >= until || wakeup_.stop_requested()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void RunMonitor::take_operator() {
  const auto check = [&](const despin::RunControl& c) {
    return check_run_control(c, target_id_, {true, operator_.paused, operator_.fire_held});
  };
  while (auto c = take_valid(operator_in_, rejected_, check)) {
    if (operator_in_.last_writer_name() != "despin-console") continue;  // the supervisor's own
    ++operator_.commands;
    switch (c->command()) {
      case despin::RUN_PAUSE: operator_.paused = true; break;
      case despin::RUN_RESUME:
        operator_.paused = false;
        last_progress_ = Clock::now();  // the stall watch starts again
        break;
      case despin::RUN_STOP: operator_.stopped = true; break;
      case despin::RUN_HOLD_FIRE: operator_.fire_held = true; break;
      case despin::RUN_RELEASE_FIRE: operator_.fire_held = false; break;
      case despin::RUN_START: break;
    }
  }
}

bool RunMonitor::operator_stopped_within(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (take_operator(); !operator_.stopped && Clock::now() < deadline; take_operator())
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  return operator_.stopped;
}

void RunMonitor::start_clock() {
  t_start_ = last_progress_ = Clock::now();
}

int64_t RunMonitor::now_ns() const {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t_start_).count();
}

// One handler per topic for the live readers and the recording alike; true when the sample
// was new to the join (a repeat is ignored). Arrival times only for live samples.
bool RunMonitor::on_state(const despin::TwinState& s, bool live) {
  const mission::TwinState st = from_wire(s);
  const bool added = join_.add_state(st, s.pulses_applied(), s.end_of_run());
  if (added && live) {
    arrivals_.state(s.seq(), now_ns());
    arrivals_.state_written(s.seq(), state_in_.last_source_time_ns());
  }
  if (run_.closed_loop) {
    grow_to(twin_side_, s.seq());
    if (!twin_side_[s.seq()])
      twin_side_[s.seq()] = TwinSide{st, {s.coupling_scale(), s.coupling_scale_sigma(), s.omega_sigma_rad_s()},
                                     s.measurements()};
  }
  if (s.seq() >= last_seq_ && live) {
    last_seq_ = s.seq();
    last_progress_ = Clock::now();
  }
  return added;
}

bool RunMonitor::on_aim(const despin::AimCommand& a, bool live) {
  const optimise::AimDecision aim = from_wire(a);
  const bool added = join_.add_aim(a.seq(), aim);
  if (added && live) arrivals_.aim(a.seq(), now_ns());
  if (run_.closed_loop) truth_join_.add_aim(a.seq(), aim);
  return added;
}

bool RunMonitor::on_result(const despin::PulseResult& r, bool live) {
  const bool added = join_.add_result(r.seq(), from_wire(r), r.held());
  if (added && live) arrivals_.result(r.seq(), now_ns());
  return added;
}

bool RunMonitor::on_truth(const despin::PlantTruth& t) {
  const TruthSample s = from_wire(t);
  true_coupling_scale_ = s.coupling_scale;
  const bool added = truth_join_.add_state(s.state, s.state.seq, s.end_of_run);
  if (!s.end_of_run) truth_join_.add_result(s.state.seq, s.pulse, s.held);
  grow_to(truth_states_, s.state.seq);
  if (!truth_states_[s.state.seq]) truth_states_[s.state.seq] = s.state;
  return added;
}

bool RunMonitor::take_samples() {
  bool any = false;
  const auto ok = [this](const auto& x) { return of_this_run(x, max_seq_, target_id_); };
  while (auto s = take_valid(state_in_, rejected_, ok)) {
    any = true;
    on_state(*s, true);
  }
  while (auto d = take_valid(disturbance_in_, rejected_, ok)) {
    any = true;
    arrivals_.disturbance(d->seq(), now_ns());
  }
  while (auto a = take_valid(aim_in_, rejected_, ok)) {
    any = true;
    on_aim(*a, true);
  }
  while (auto r = take_valid(pulse_in_, rejected_, ok)) {
    any = true;
    on_result(*r, true);
  }
  if (truth_in_) {
    while (auto t = take_valid(*truth_in_, rejected_, ok)) {
      any = true;
      on_truth(*t);
    }
  }
  return any;
}

uint64_t RunMonitor::take_from_recording(const std::string& mcap_path) {
  const mcap::Reader rec = mcap::Reader::open(mcap_path);
  uint64_t added = 0;
  // The same judge as the live readers (the recording holds every writer's samples, a forging
  // peer's too).
  const auto ok = [this](const auto& x) { return !of_this_run(x, max_seq_, target_id_); };
  RecordedSampleHandlers on;
  on.state = [&](const despin::TwinState& s) { added += ok(s) && on_state(s, false); };
  on.aim = [&](const despin::AimCommand& a) { added += ok(a) && on_aim(a, false); };
  on.result = [&](const despin::PulseResult& r) { added += ok(r) && on_result(r, false); };
  if (run_.closed_loop) on.truth = [&](const despin::PlantTruth& t) { added += ok(t) && on_truth(t); };
  for_each_recorded_sample(rec, on);
  return added;
}

void RunMonitor::complete_from_recording(const std::vector<std::string>& files) {
  const std::string gap = first_gap();
  uint64_t n = 0;
  std::string names;
  for (const std::string& f : files) {
    n += take_from_recording(f);
    names += (names.empty() ? "" : " + ") + f;
  }
  const uint64_t recomputed = recompute_lost_aims();
  if (!complete())
    throw std::runtime_error("pulse-cycle samples lost: " + first_gap() + " (not in the recording " + names + " either)");
  std::cerr << "despin run: ";
  if (!files.empty()) {
    std::cerr << n << " pulse-cycle samples the supervisor missed (first: " << gap << ") taken from the recording " << names;
    if (recomputed > 0) std::cerr << "; ";
  }
  if (recomputed > 0) std::cerr << recomputed << " AimCommand(s) that reached the tracer only recomputed";
  std::cerr << std::endl;
}

uint64_t RunMonitor::recompute_lost_aims() {
  const std::vector<mission::TwinState> states = join_.states_of_aims_lost_after_firing();
  if (states.empty()) return 0;
  const std::vector<optimise::AimDecision> aims = services::recompute_lost_aims(scn_, states);
  for (const optimise::AimDecision& aim : aims) {
    std::cerr << "despin run: AimCommand " << aim.seq << " was fired but neither this supervisor nor the recording "
              << "has it (a despin-optimiser killed between its sends, docs/faults.md); recomputed from TwinState "
              << aim.seq << " by the optimiser core" << std::endl;
    join_.add_aim(aim.seq, aim);
    if (run_.closed_loop) truth_join_.add_aim(aim.seq, aim);
  }
  recomputed_aims_ += aims.size();
  return aims.size();
}

bool RunMonitor::complete() const { return join_.complete() && (!run_.closed_loop || truth_join_.complete()); }

std::string RunMonitor::first_gap() const {
  std::string g = join_.first_gap();
  if (g.empty() && run_.closed_loop) {
    g = truth_join_.first_gap();
    if (!g.empty()) g = "truth: " + g;
  }
  return g;
}

RunMonitor::Joined RunMonitor::join() const {
  Joined out;
  mission::PulseJoiner::Joined twin = join_.join();
  out.deadline_misses = twin.deadline_misses;
  out.missed_seqs = twin.missed_seqs;
  if (!run_.closed_loop) {
    out.pulses = std::move(twin);
    return out;
  }
  out.pulses = truth_join_.join();
  out.true_coupling_scale = true_coupling_scale_;
  const uint64_t n = out.pulses.records.size();
  for (uint64_t k = 0; k < n; ++k) {
    if (k >= twin_side_.size() || !twin_side_[k] || k >= truth_states_.size() || !truth_states_[k])
      throw mission::PulseJoinError("pulse-cycle samples lost: resync row " + std::to_string(k) + " incomplete");
    const TwinSide& t = *twin_side_[k];
    out.resync.push_back(mission::resync_row(t.state, *truth_states_[k], t.estimate, t.measurements));
  }
  return out;
}

}  // namespace despin::services
