// Mission figures from a pulse sequence (docs/physics.md "Mission figures", paper §5.2 and §5.4).
// Field names are the stable keys of OUT/summary.json (documented in the README).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mission/runs/pulse_record.hpp"
#include "mission/runs/summary_inputs.hpp"

namespace despin::mission {

struct MissionSummary {
  uint64_t pulses_fired = 0;
  uint64_t pulses_held = 0;
  double sim_time_s = 0.0;
  double energy_fired_J = 0.0, energy_clipped_J = 0.0, energy_on_target_J = 0.0;
  double energy_restricted_J = 0.0, energy_missed_J = 0.0;
  Vec3 delta_L_N_kgm2_s = Vec3::Zero();
  double spin_period_s = 0.0;                   // 2π / |ω0|
  double revolutions = 0.0;                     // sim_time / spin period
  double delta_L_z_per_rev_kgm2_s = 0.0;        // along the initial L direction, per revolution
  double transverse_delta_L_per_rev_kgm2_s = 0.0;
  double energy_on_target_per_rev_J = 0.0;
  double initial_L_kgm2_s = 0.0;
  double capture_L_kgm2_s = 0.0;
  double despin_time_estimate_days = 0.0;       // < 0 when the spin is not decreasing
  double mean_power_W = 0.0;                    // Eq. 14 with the energy on target (paper)
  double mean_power_fired_W = 0.0;              // Eq. 14 with the energy fired
  Vec3 omega_final_B_rad_s = Vec3::Zero();
  double max_transverse_rate_deg_s = 0.0;
  double final_rate_deg_s = 0.0;
};

MissionSummary summarise(const std::vector<PulseRecord>& records, const SummaryInputs& in);
nlohmann::json to_json(const MissionSummary& s);

}  // namespace despin::mission
