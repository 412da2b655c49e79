// The in-process closed loop (docs/resync.md): the optimiser aims with the twin's estimate;
// the twin predicts the pulse's ΔL on its own state (its tracer); the plant fires the same
// steered aim and disturbance on the true state with ΔL × true k; the plant's sensors measure
// the truth and the estimator corrects the twin with what has arrived by each pulse instant.
#pragma once

#include "mission/runs/inproc_run.hpp"

namespace despin::mission {

// records: the truth's pulses (what really happened); resync: the twin against the truth.
RunResult run_closed_loop(const scenario::LoadedScenario& scn, const TargetModel& model,
                             const StopRule& stop, uint64_t seed, const ProgressFn& progress);

// The pulse as it really happened on the truth: the traced output × the true coupling scale
// (impulses and c_m scale; energies and hits do not). Shared with despin-plant.
trace::PulseOutput scaled_by_coupling(trace::PulseOutput traced, double coupling_scale);

}  // namespace despin::mission
