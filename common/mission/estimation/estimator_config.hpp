// The estimator's configuration from a loaded scenario (scenario `resync`, docs/resync.md).
#pragma once

#include "mission/cores/target_model.hpp"
#include "mission/estimation/twin_estimator.hpp"
#include "scenario/scenario_loader.hpp"

namespace despin::mission {

// Resynchronisation policy of the scenario; kNone when the block is absent.
ResyncPolicy resync_policy(const scenario::LoadedScenario& scn);
// The twin's estimator: the twin's model and initial state, the scenario's EKF tuning.
EstimatorConfig estimator_config(const scenario::LoadedScenario& scn, const TargetModel& model);

}  // namespace despin::mission
