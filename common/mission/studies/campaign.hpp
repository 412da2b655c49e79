// Parameter sweeps with Monte Carlo samples over in-process runs (`despin campaign`),
// e.g. the paper's Fig. 7: ΔL_z per revolution against jitter RMS, with and without the
// robust merit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mission/outputs/mission_summary.hpp"
#include "scenario/scenario_loader.hpp"

namespace despin::mission {

// One swept dimension: every path in `paths` gets the same value (so both jitter angles can
// move together); values FROM, FROM+STEP, ... ≤ TO.
struct SweepAxis {
  std::vector<std::string> paths;
  std::vector<double> values;
};

// Parses "PATH[,PATH...]=FROM:TO:STEP"; throws std::invalid_argument with the reason.
SweepAxis parse_sweep(const std::string& text);

struct CampaignPoint {
  std::vector<double> values;  // one per axis
  int sample = 0;
  uint64_t seed = 0;
  MissionSummary summary;
};

struct CampaignConfig {
  std::string scenario_path;
  std::vector<scenario::Override> base_overrides;
  std::vector<SweepAxis> axes;  // Cartesian product
  int samples = 1;              // Monte Carlo samples per point
};

// Seed of sample s: a fixed mix of the scenario's base seed and s (the same for every sweep
// point, so curves compare with common random numbers).
uint64_t sample_seed(uint64_t base_seed, int sample);

// Runs every point × sample (in parallel across cores; each result is independent of the
// thread count). Every scenario is validated before the first run starts.
std::vector<CampaignPoint> run_campaign(const CampaignConfig& cfg);

// campaign.csv: one row per run; campaign.png: mean ΔL_z per revolution against the first
// axis, one series per value of the second axis (if any), error bars from the samples.
void write_campaign_outputs(const CampaignConfig& cfg, const std::vector<CampaignPoint>& points,
                            const std::string& out_dir);

}  // namespace despin::mission
