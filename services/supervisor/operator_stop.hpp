// The operator's STOP (despin-console, docs/console.md) in a distributed run: the run ends at
// its last state, exit 0, `"complete": false`, `"stop_reason": "operator_stop"`; it is not a
// failure, and the supervisor does not ask the recording for the rest.
#pragma once

#include "run_monitor.hpp"
#include "run_recording.hpp"

namespace despin::services {

// After the collect loop: when the operator stopped the run, says so and lets the joins end at
// their last state. Returns whether the run was stopped.
bool end_at_operator_stop(RunMonitor& monitor);

// A service exit seen during the run may come just before the operator's STOP that caused it:
// true when a STOP arrives within 1 s (the exit is then no death).
bool exit_from_operator_stop(RunMonitor& monitor);

// After the services and the recorder stopped: a run that ended with a gap (its supervisor
// frozen, docs/faults.md) takes the missing samples from the recording; a stopped run ends at
// its last state by design.
void complete_unless_stopped(RunMonitor& monitor, const RunRecording& recording);

}  // namespace despin::services
