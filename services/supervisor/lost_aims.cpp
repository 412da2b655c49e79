#include "lost_aims.hpp"

#include "mission/cores/core_configs.hpp"
#include "mission/cores/target_model.hpp"

namespace despin::services {

std::vector<optimise::AimDecision> recompute_lost_aims(const scenario::LoadedScenario& scn,
                                                       const std::vector<mission::TwinState>& states) {
  std::vector<optimise::AimDecision> out;
  if (states.empty()) return out;
  // As despin-optimiser builds its own (services/optimiser/optimiser_service.cpp).
  const mission::TargetModel model(scn);
  optimise::AimOptimiser core(model.scene(), scn.materials, model.tracer(), mission::optimiser_config(scn));
  for (const mission::TwinState& s : states) out.push_back(core.step({s.seq, s.q_BN, s.omega_BN_B_rad_s, scn.laser_position_N_m}));
  return out;
}

}  // namespace despin::services
