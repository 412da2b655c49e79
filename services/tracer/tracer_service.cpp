#include "tracer_service.hpp"

#include "mission/runs/inproc_run.hpp"
#include "wire/sample_checks.hpp"
#include "wire/wire_convert.hpp"

namespace despin::services {

const char* const TracerService::kHelp = R"(despin-tracer: what each laser pulse does to the target (docs/architecture.md, docs/physics.md).

Matches TwinState k, AimCommand k and PointingDisturbance k by seq (not by arrival order),
fires the scenario's ray bundle along the disturbed beam against the target mesh (Embree,
first hits, per-ray coupling) and publishes PulseResult k: linear and angular impulse in N and
B, the energy split, hits, peak fluence and mean coupling; a held AimCommand gives a held,
all-zero PulseResult. A restarted tracer picks up the current pulse: its peers publish their
current sample again when its readers match.)";

void TracerService::add_flags(CLI::App& app, Options& options) {
  (void)app;
  (void)options;
}

namespace {
constexpr size_t kMaxPending = 256;  // inputs kept per topic while waiting for their partners
constexpr uint64_t kAheadSlack = 4;   // aims / disturbances accepted this far past the newest state

template <class Map>
void trim(Map& m) {
  while (m.size() > kMaxPending) m.erase(m.begin());
}
}  // namespace

TracerService::TracerService(dds::Participant& participant, ServiceShell& shell,
                             const scenario::LoadedScenario& scn, Options)
    : state_in_(participant), aim_in_(participant), disturbance_in_(participant),
      pulse_out_(participant), shell_(shell),
      model_(scn), firing_(scn, model_) {
  // Each input only from its publisher in the topology (the first live writer of it).
  shell_.accept_topology_writers(state_in_);
  shell_.accept_topology_writers(aim_in_);
  shell_.accept_topology_writers(disturbance_in_);
  counters_.rejected.set_who(kName);
  state_in_.on_data([this] { shell_.wakeup().notify(); });
  aim_in_.on_data([this] { shell_.wakeup().notify(); });
  disturbance_in_.on_data([this] { shell_.wakeup().notify(); });
}

void TracerService::repeat_if_done(uint64_t seq) {
  if (last_ && last_->seq() == seq) {
    pulse_out_.write(*last_);
    ++counters_.samples_out;
  }
}

bool TracerService::take_inputs() {
  const std::string& id = shell_.target_id();
  const auto done = [&](uint64_t seq) { return last_ && seq <= last_->seq(); };
  // Expected: states from the next pulse on, at most kMaxPending ahead of the newest state;
  // aims and disturbances from the next pulse to kAheadSlack past the newest state (one may
  // overtake its state; in real time the twin may have moved on by a few pulses). A
  // restarted tracer knows no pulse yet: any seq until its first state.
  const uint64_t next = last_ ? last_->seq() + 1 : 0;
  const auto pulse_seqs = [&] {
    if (!last_ && states_.empty()) return SeqWindow{};
    return SeqWindow{next, (states_.empty() ? next : states_.rbegin()->first) + kAheadSlack};
  };
  const auto state_check = [&](const despin::TwinState& s) -> Rejection {
    if (Rejection bad = check_twin_state(s, id)) return bad;  // content first, even of a repeat
    if (s.seq() < next) return "";                          // a repeat: the state of a pulse fired
    const uint64_t newest = states_.empty() ? UINT64_MAX - kMaxPending : states_.rbegin()->first;
    return check_twin_state(s, id, {next, newest + kMaxPending});
  };
  bool any = false;
  std::vector<uint64_t> repeats;
  while (auto s = state_in_.take()) {  // repeats first: answered with the last PulseResult
    any = true;
    if (const Rejection why = state_check(*s)) {
      if (why->empty()) {
        if (done(s->seq()) && !s->end_of_run()) repeats.push_back(s->seq());
      } else {
        counters_.rejected.add(*why, "TwinState", s->seq());
      }
      continue;
    }
    if (!state_in_.last_from_accepted_writer()) {
      counters_.rejected.add("unexpected_writer", "TwinState", s->seq(), "from '" + state_in_.last_writer_name() + "'");
      continue;
    }
    if (s->end_of_run()) continue;
    ++counters_.samples_in;
    states_[s->seq()] = std::move(*s);
  }
  for (uint64_t k : repeats) repeat_if_done(k);
  const auto aim_check = [&](const despin::AimCommand& a) -> Rejection {
    if (Rejection bad = check_aim(a, id)) return bad;  // content first, even of a repeat
    if (done(a.seq())) return "";                       // a repeat
    return check_aim(a, id, pulse_seqs());
  };
  while (auto a = take_valid(aim_in_, counters_.rejected, aim_check)) {
    any = true;
    ++counters_.samples_in;
    aims_[a->seq()] = std::move(*a);
  }
  const auto disturbance_check = [&](const despin::PointingDisturbance& d) -> Rejection {
    if (Rejection bad = check_disturbance(d, id)) return bad;
    if (done(d.seq())) return "";
    return check_disturbance(d, id, pulse_seqs());
  };
  while (auto d = take_valid(disturbance_in_, counters_.rejected, disturbance_check)) {
    any = true;
    ++counters_.samples_in;
    disturbances_[d->seq()] = std::move(*d);
  }
  trim(states_);
  trim(aims_);
  trim(disturbances_);
  return any;
}

void TracerService::fire_ready() {
  // The newest seq with all three inputs; older incomplete ones are stale (real time).
  for (auto it = states_.rbegin(); it != states_.rend(); ++it) {
    const uint64_t k = it->first;
    auto a = aims_.find(k);
    auto d = disturbances_.find(k);
    if (a == aims_.end() || d == disturbances_.end()) continue;
    const mission::TwinState state = from_wire(it->second);
    const optimise::AimDecision aim = from_wire(a->second);
    const auto out = firing_.fire(state, aim, from_wire(d->second));
    last_ = to_wire(out ? &*out : nullptr, k, state.t_s, shell_.target_id());
    pulse_out_.write(*last_);
    ++counters_.samples_out;
    counters_.last_seq = k;
    counters_.t_s = state.t_s;
    states_.erase(states_.begin(), states_.upper_bound(k));
    aims_.erase(aims_.begin(), aims_.upper_bound(k));
    disturbances_.erase(disturbances_.begin(), disturbances_.upper_bound(k));
    return;
  }
}

int TracerService::run() {
  if (!shell_.wait_until_ready([&] {
        return first_missing({shell_.missing_writers(state_in_), shell_.missing_writers(aim_in_),
                              shell_.missing_writers(disturbance_in_), shell_.missing_readers(pulse_out_)});
      })) {
    return 0;
  }
  if (!shell_.wait_for_start(counters_)) return 0;
  while (!shell_.stopping()) {
    const uint64_t gen = shell_.wakeup().generation();
    shell_.poll_control();
    const bool any = take_inputs();
    fire_ready();
    shell_.beat(shell_.paused() ? despin::SERVICE_PAUSED : despin::SERVICE_RUNNING, counters_);
    if (!any) shell_.wakeup().wait(gen, std::chrono::steady_clock::now() + std::chrono::milliseconds(50));
  }
  shell_.beat(despin::SERVICE_STOPPING, counters_, {}, true);
  pulse_out_.wait_for_acknowledgments(std::chrono::seconds(5));
  return 0;
}

}  // namespace despin::services
