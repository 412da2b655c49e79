// The pulse cycle (docs/architecture.md) with the cores wired directly in one process
// (`despin run --mode inproc`). The distributed run wires the same cores over DDS; both build
// their records through the same pulse join (runs/pulse_join.hpp).
#pragma once

#include <functional>
#include <vector>

#include "mission/cores/core_configs.hpp"
#include "mission/runs/map_pictures_at.hpp"
#include "mission/runs/pulse_record.hpp"
#include "mission/runs/resync_record.hpp"
#include "mission/runs/summary_inputs.hpp"

namespace despin::mission {

struct RunResult {
  // Open loop: the twin's pulses. Closed loop: the truth's (the plant's state before each
  // pulse and the pulse as fired on it, × the true coupling scale); resync holds the
  // twin's estimate against it.
  std::vector<PulseRecord> records;
  SummaryInputs summary_inputs;
  std::vector<ResyncRecord> resync;  // closed loop only
  ResyncStats resync_stats;          // closed loop only
};

using ProgressFn = std::function<void(uint64_t done, uint64_t total)>;

// What the summary needs from the start of a run: the initial state and the scenario's rate,
// efficiency and capture rate (the final state is the caller's).
SummaryInputs initial_summary_inputs(const scenario::LoadedScenario& scn, const StopRule& stop,
                                     const TwinState& initial);

// Runs the pulse cycle until `stop` says so; closed loop (runs/closed_loop_run.hpp) when the
// scenario's resync policy is not none.
RunResult run_inproc(const scenario::LoadedScenario& scn, const TargetModel& model,
                        const StopRule& stop, uint64_t seed, const ProgressFn& progress = {},
                        const MapPictureRequest* pictures = nullptr);

}  // namespace despin::mission
