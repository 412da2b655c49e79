// A despin-recorder that dies during a run is replaced on the next file (docs/faults.md,
// "recorder killed"): run.mcap, then run.2.mcap, ... A lockstep run is paused (RunControl
// PAUSE) until the new recorder has subscribed, so that it gets from the writers' history (the
// last 1024 samples per topic) everything the dead one had not flushed; a real-time run goes on
// (1024 samples are 10 s at 100 Hz). The cut file is recovered in place when the run ends
// (RecorderProcess::recover_cut_files); `despin report A.mcap B.mcap` joins the files.
#pragma once

#include <string>

#include "recorder_process.hpp"
#include "run_monitor.hpp"

namespace despin::services {

inline constexpr size_t kRecorderRestarts = 3;  // recorder deaths a run survives

// Says what died, at which seq and where the recording goes on. Throws when the new recorder
// does not subscribe within timeout_s.
void replace_dead_recorder(RecorderProcess& recorder, RunMonitor& monitor, int domain_id,
                           const std::string& security_dir, bool lockstep, double timeout_s);

}  // namespace despin::services
