// Mission comparison across targets (`despin compare SCENARIO... --revolutions N --out DIR`,
// docs/targets.md): every scenario runs in-process for N revolutions of its initial spin (in parallel
// across scenarios), and the figures land in one table (CSV + Markdown) and plots.
#pragma once

#include <string>
#include <vector>

#include "mission/outputs/mission_summary.hpp"
#include "scenario/override.hpp"

namespace despin::mission {

struct CompareConfig {
  std::vector<std::string> scenario_paths;
  std::vector<scenario::Override> overrides;  // applied to every scenario (lighter settings)
  double revolutions = 1.0;                   // > 0, of each target's initial spin
};

// One target's figures. Derived columns (beside MissionSummary's):
//   energy_to_capture_J = (energy_fired_J / sim_time_s) · despin_time_estimate_days · 86400
//   (the laser energy fired at the run's mean rate until the capture estimate; < 0 if none).
struct CompareRow {
  std::string target;          // target.name
  std::string scenario_path;
  uint64_t pulses = 0;         // fired + held
  double pulse_energy_J = 0.0;
  double rep_rate_hz = 0.0;
  double capture_rate_deg_s = 0.0;
  double energy_to_capture_J = -1.0;
  MissionSummary summary;
};

// Validates every scenario before the first run; throws std::invalid_argument for a bad
// config and ScenarioError for a bad scenario. Rows follow scenario_paths' order; results do
// not depend on the thread count.
std::vector<CompareRow> run_compare(const CompareConfig& cfg);

extern const char* const kCompareCsvHeader;
std::string compare_csv(const std::vector<CompareRow>& rows);       // 17 significant digits
std::string compare_markdown(const std::vector<CompareRow>& rows);  // engineering units

// DIR/compare.csv, DIR/compare.md, DIR/compare_despin_days.png (de-spin estimate per target)
// and DIR/compare_delta_L.png (ΔL_z per revolution relative to L0, per target).
void write_compare_outputs(const std::vector<CompareRow>& rows, const std::string& out_dir);

}  // namespace despin::mission
