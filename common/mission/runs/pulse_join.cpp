#include "mission/runs/pulse_join.hpp"

namespace despin::mission {

PulseRecord make_record(const TwinState& state, const optimise::AimDecision& aim,
                        const trace::PulseOutput* result) {
  PulseRecord r;
  r.seq = state.seq;
  r.t_s = state.t_s;
  r.omega_BN_B_rad_s = state.omega_BN_B_rad_s;
  r.L_N_kgm2_s = state.L_N_kgm2_s;
  r.held = aim.hold_fire || result == nullptr;
  r.aim_dir_N = aim.aim_dir_N;
  r.aim_point_B_m = aim.aim_point_B_m;
  if (result != nullptr) {
    r.delta_L_N_kgm2_s = result->delta_L_N_kgm2_s;
    r.delta_L_B_kgm2_s = result->delta_L_B_kgm2_s;
    r.delta_p_N_Ns = result->delta_p_N_Ns;
    r.energy_fired_J = result->energy_fired_J;
    r.energy_clipped_J = result->energy_clipped_J;
    r.energy_on_target_J = result->energy_on_target_J;
    r.energy_restricted_J = result->energy_restricted_J;
    r.energy_missed_J = result->energy_missed_J;
    r.hits = result->hits;
    r.peak_fluence_J_cm2 = result->peak_fluence_J_cm2;
    r.mean_cm_Ns_J = result->mean_cm_Ns_J;
  }
  return r;
}

PulseJoiner::PulseJoiner(PulseJoinOptions options) : options_(options) {}

PulseJoiner::Slot& PulseJoiner::slot(uint64_t seq, const char* what) {
  if (seq > options_.max_seq) {
    throw PulseJoinError(std::string(what) + " with seq " + std::to_string(seq) + " beyond the run's " +
                         std::to_string(options_.max_seq) + " pulses");
  }
  if (seq >= slots_.size()) slots_.resize(seq + 1);
  return slots_[seq];
}

bool PulseJoiner::add_state(const TwinState& state, uint64_t pulses_applied, bool end_of_run) {
  Slot& s = slot(state.seq, "TwinState");
  if (end_of_run && !end_seq_) end_seq_ = state.seq;  // a repeat may carry the end flag
  if (s.state) return false;
  s.state = state;
  s.pulses_applied = pulses_applied;
  if (state.seq > last_state_seq_) last_state_seq_ = state.seq;
  return true;
}

bool PulseJoiner::add_aim(uint64_t seq, const optimise::AimDecision& aim) {
  Slot& s = slot(seq, "AimCommand");
  if (s.aim) return false;
  s.aim = Aim{aim.hold_fire, aim.aim_dir_N, aim.aim_point_B_m};
  return true;
}

bool PulseJoiner::add_result(uint64_t seq, const trace::PulseOutput& result, bool held) {
  Slot& s = slot(seq, "PulseResult");
  if (s.result) return false;
  s.result = result;
  s.result->hit_points.clear();
  s.result->hit_points.shrink_to_fit();
  s.held = held;
  return true;
}

std::optional<uint64_t> PulseJoiner::end() const {
  if (end_seq_) return end_seq_;
  if (options_.allow_truncated && !slots_.empty() && slots_[last_state_seq_].state) return last_state_seq_;
  return std::nullopt;
}

std::string PulseJoiner::gap(uint64_t k, uint64_t end) const {
  const auto missing = [](const char* what, uint64_t seq) { return std::string(what) + " " + std::to_string(seq) + " missing"; };
  if (k >= slots_.size() || !slots_[k].state) return missing("TwinState", k);
  if (k == end) return {};
  if (k + 1 >= slots_.size() || !slots_[k + 1].state) return missing("TwinState", k + 1);
  const Slot& p = slots_[k];
  const bool applied = slots_[k + 1].pulses_applied > p.pulses_applied;
  if (!applied) return options_.lockstep ? "lockstep twin skipped pulse " + std::to_string(k) : std::string();
  if (!p.aim) return missing("AimCommand", k);
  if (!p.result) return missing("PulseResult", k);
  return {};
}

bool PulseJoiner::complete() const { return end_seq_ && first_gap().empty(); }

std::vector<TwinState> PulseJoiner::states_of_aims_lost_after_firing() const {
  std::vector<TwinState> out;
  for (uint64_t k = 0; k + 1 < slots_.size(); ++k) {
    const Slot& p = slots_[k];
    const Slot& next = slots_[k + 1];
    if (p.state && next.state && next.pulses_applied > p.pulses_applied && !p.aim && p.result && !p.held)
      out.push_back(*p.state);
  }
  return out;
}

std::string PulseJoiner::first_gap() const {
  const std::optional<uint64_t> e = end();
  if (!e) {  // every pulse so far must be whole; then the end state is what is missing
    const uint64_t n = slots_.size();
    for (uint64_t k = 0; k + 1 < n; ++k)
      if (std::string g = gap(k, n); !g.empty()) return g;
    return "TwinState " + std::to_string(n) + " (end of run) missing";
  }
  for (uint64_t k = 0; k <= *e; ++k)
    if (std::string g = gap(k, *e); !g.empty()) return g;
  return {};
}

PulseJoiner::Joined PulseJoiner::join() const {
  if (const std::string g = first_gap(); !g.empty()) throw PulseJoinError("pulse-cycle samples lost: " + g);
  Joined out;
  const uint64_t n = *end();
  out.truncated = !end_seq_;
  out.records.reserve(n);
  for (uint64_t k = 0; k < n; ++k) {
    const Slot& p = slots_[k];
    const bool applied = slots_[k + 1].pulses_applied > p.pulses_applied;
    optimise::AimDecision aim;  // default hold fire: no AimCommand arrived in time
    if (p.aim) {
      aim.hold_fire = p.aim->hold_fire;
      aim.aim_dir_N = p.aim->aim_dir_N;
      aim.aim_point_B_m = p.aim->aim_point_B_m;
    }
    const trace::PulseOutput* r = (applied && !p.held) ? &*p.result : nullptr;
    if (!applied) {
      ++out.deadline_misses;
      out.missed_seqs.push_back(k);
    }
    out.records.push_back(make_record(*p.state, aim, r));
  }
  out.first = *slots_[0].state;
  out.last = *slots_[n].state;
  return out;
}

}  // namespace despin::mission
