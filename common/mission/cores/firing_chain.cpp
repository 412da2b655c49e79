#include "mission/cores/firing_chain.hpp"

#include "mission/cores/core_configs.hpp"

namespace despin::mission {

trace::PulseInput pulse_input(const TwinState& state, const optimise::AimDecision& aim,
                              const trace::Disturbance& dist, const Vec3& laser_position_N_m) {
  trace::PulseInput in;
  in.q_BN = state.q_BN;
  in.laser_position_N_m = laser_position_N_m;
  in.aim_dir_N = aim.aim_dir_N;
  in.disturbance = dist;
  return in;
}

FiringChain::FiringChain(const scenario::LoadedScenario& scn, const TargetModel& model)
    : steering_(beam_steering_config(scn)),
      tracer_(&model.tracer()),
      laser_position_N_m_(scn.laser_position_N_m) {
  // A range error fires a beam focused elsewhere than the one the optimiser plans with.
  if (scn.proto.pointing().range_error_m() != 0.0) {
    defocused_ = std::make_unique<trace::AblationTracer>(model.scene(), scn.materials,
                                                         fired_beam_config(scn), model.tracer().config());
    tracer_ = defocused_.get();
  }
}

void FiringChain::reset() { steering_.reset(); }

std::optional<trace::PulseOutput> FiringChain::fire(const TwinState& state,
                                                    const optimise::AimDecision& commanded,
                                                    const trace::Disturbance& dist) {
  const optimise::AimDecision aim = steering_.step(commanded).fired;
  if (aim.hold_fire) return std::nullopt;
  return tracer_->fire(pulse_input(state, aim, dist, laser_position_N_m_));
}

}  // namespace despin::mission
