#include "mission/runs/pulse_sources.hpp"

#include <algorithm>

#include "mission/runs/pulse_join.hpp"

namespace despin::mission {

ModelPulseSource::ModelPulseSource(forecast::RollModel& model, const scenario::LoadedScenario& scn)
    : model_(model), pulse_energy_J_(scn.beam.pulse_energy_J) {}

PulseRecord ModelPulseSource::pulse(const TwinState& state) {
  PulseRecord r;
  r.seq = state.seq;
  r.t_s = state.t_s;
  r.omega_BN_B_rad_s = state.omega_BN_B_rad_s;
  r.L_N_kgm2_s = state.L_N_kgm2_s;
  const forecast::PulseResponse p = model_.at(state.q_BN);
  r.held = !(p.fired > 0.0);
  if (r.held) return r;
  r.delta_L_B_kgm2_s = p.delta_L_B_kgm2_s;
  r.delta_L_N_kgm2_s = state.q_BN * p.delta_L_B_kgm2_s;
  r.delta_p_N_Ns = state.q_BN * p.delta_p_B_Ns;
  r.energy_fired_J = pulse_energy_J_ * p.fired;
  r.energy_on_target_J = p.energy_on_target_J;
  r.energy_restricted_J = p.energy_restricted_J;
  r.energy_missed_J = std::max(0.0, r.energy_fired_J - p.energy_on_target_J - p.energy_restricted_J);
  return r;
}

ExactPulseSource::ExactPulseSource(const scenario::LoadedScenario& scn, const TargetModel& model, uint64_t seed,
                                   uint64_t jitter_seq_offset)
    : jitter_(jitter_config(scn, seed)),
      jitter_seq_offset_(jitter_seq_offset),
      optimiser_(model.scene(), scn.materials, model.tracer(), optimiser_config(scn)),
      firing_(scn, model),
      laser_position_N_m_(scn.laser_position_N_m) {}

void ExactPulseSource::reset() {
  optimiser_.reset();
  firing_.reset();
}

PulseRecord ExactPulseSource::pulse(const TwinState& state) {
  const trace::Disturbance dist = jitter_.at(state.seq - std::min(state.seq, jitter_seq_offset_));
  const optimise::AimDecision aim =
      optimiser_.step({state.seq, state.q_BN, state.omega_BN_B_rad_s, laser_position_N_m_});
  const auto result = firing_.fire(state, aim, dist);
  return make_record(state, aim, result ? &*result : nullptr);
}

}  // namespace despin::mission
