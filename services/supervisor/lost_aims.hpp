// AimCommands that reached the tracer and nobody else. A despin-optimiser killed between its
// sends (kill -9 while its writer went through the readers' locators) leaves the tracer with
// AimCommand k, the supervisor and the recorder without it; the pulse was fired and the run went
// on (the replacement optimiser answers the next state), but a dead writer repairs nothing, so
// the join lacked that aim and the run failed at its end (docs/faults.md, "A sample its dying
// writer sent to one reader"). The optimiser core is deterministic per state (no dependence on
// earlier pulses, thread count or timing: optimise/aim_optimiser.hpp), so the supervisor
// recomputes the lost aim from TwinState k with the same core the service runs, configured from
// the same scenario, and says so.
#pragma once

#include <vector>

#include "mission/cores/twin_core.hpp"
#include "optimise/aim_optimiser.hpp"
#include "scenario/scenario_loader.hpp"

namespace despin::services {

// The aims the optimiser service computed for `states` (builds the target model once).
std::vector<optimise::AimDecision> recompute_lost_aims(const scenario::LoadedScenario& scn,
                                                       const std::vector<mission::TwinState>& states);

}  // namespace despin::services
