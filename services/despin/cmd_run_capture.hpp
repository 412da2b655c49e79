// despin run --until-capture, in process: the whole de-spin from the response model (or the
// exact cycle with --exact), streamed outputs, exact windows, Ctrl-C writes what ran.
#pragma once

#include <atomic>
#include <string>

#include "scenario/scenario_loader.hpp"

namespace despin::cli {

struct CaptureArgs {
  bool exact = false;                 // every pulse through the exact cycle (no model)
  std::string rows = "per-revolution";  // per-pulse | per-revolution
  std::string model_cache;            // cache folder (default: $XDG_CACHE_HOME/despin)
  bool no_model_cache = false;
  bool tie_rings = false;  // mission::tie_with_rings() and growing_lattices() instead of the defaults
  int coarse_azimuth_nodes = 0;  // with tie_rings: the nutating lattices' cells' nodes (0: the model's)
  int exact_windows = 5;              // from the start to near capture; 0 = none
  int window_samples = 1520;          // pulses per exact window at least
  bool no_plots = false;
  int max_cells = 0;                  // > 0: stop (cell_limit) rather than build one cell more
  double stall_window_s = 0.0;        // > 0: spin_not_decreasing over this span (default one day)
};

// The fast-cycle options a mission-scale run uses unless --set says otherwise
// (docs/performance.md); prepended to the overrides so the user's --set wins.
std::vector<scenario::Override> mission_cycle_overrides();

// Returns the exit code: 0, or 130 after Ctrl-C (the summary of what ran, "complete": false).
// Installs the SIGINT/SIGTERM handling itself: call it before any other thread exists.
int run_capture(const scenario::LoadedScenario& scn, const CaptureArgs& args);
// The same with the caller's stop flag (set by the caller's services::StopSignals, made before
// any thread, e.g. by `despin compare`, whose first stage starts TBB threads).
int run_capture(const scenario::LoadedScenario& scn, const CaptureArgs& args, const std::atomic<bool>& stop);

}  // namespace despin::cli
