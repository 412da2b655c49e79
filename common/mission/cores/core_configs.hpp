// Builds each core's Config from a loaded scenario: one place, so the in-process run and
// the DDS services configure their cores identically (bit-identical results depend on it).
#pragma once

#include <cstdint>

#include "mission/cores/beam_steering.hpp"
#include "mission/cores/jitter_core.hpp"
#include "mission/cores/plant_core.hpp"
#include "mission/cores/target_model.hpp"
#include "mission/cores/twin_core.hpp"
#include "optimise/aim_optimiser.hpp"
#include "scenario/scenario_loader.hpp"

namespace despin::mission {

TwinConfig twin_config(const scenario::LoadedScenario& scn, const TargetModel& model);
JitterConfig jitter_config(const scenario::LoadedScenario& scn, uint64_t seed);
optimise::OptimiserConfig optimiser_config(const scenario::LoadedScenario& scn);

// Beam steering (scenario `pointing`): boresight = laser → target centre of mass.
BeamSteeringConfig beam_steering_config(const scenario::LoadedScenario& scn);
// The beam that fires: scn.beam with the focus shifted by pointing.range_error_m (defocus).
physics::BeamConfig fired_beam_config(const scenario::LoadedScenario& scn);

// How many pulses a run lasts, resolved from the scenario's stop condition.
struct StopRule {
  uint64_t max_pulses = 0;       // hard bound
  bool until_capture = false;    // also stop once |ω| < capture rate
  double capture_rate_rad_s = 0.0;
};
StopRule stop_rule(const scenario::LoadedScenario& scn);

// The truth world: the twin's configuration with the plant overrides (inertia, initial rate,
// coupling scale) and the sensors; noise seeded from `seed`.
PlantConfig plant_config(const scenario::LoadedScenario& scn, const TargetModel& model, uint64_t seed);

}  // namespace despin::mission
