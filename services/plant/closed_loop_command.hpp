// `despin-plant closed-loop`: the whole closed loop (docs/resync.md) in one process (the twin's
// estimator, the optimiser, the plant and its sensors), writing its outputs.
#pragma once

#include <string>
#include <vector>

namespace despin::services {

struct ClosedLoopOptions {
  std::string scenario;
  std::vector<std::string> sets;  // path=value overrides
  std::string out_dir;            // default: the scenario's run.output_dir
};

// OUT/summary.json (mission figures of the truth + "resync"), OUT/pulses.csv (the truth),
// OUT/resync.csv, OUT/resync_rate_error.png, OUT/resync_k.png. Returns the exit code.
int run_closed_loop_command(const ClosedLoopOptions& o);

}  // namespace despin::services
