// A recording back into a mission (`despin report FILE.mcap --out DIR`): the TwinState,
// AimCommand and PulseResult messages of one target go through the pulse join
// (mission/runs/pulse_join.hpp) exactly as in a live run, so the rebuilt pulses.csv equals the
// live run's; the outputs are written by the mission library's writers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mcap/reader.hpp"
#include "mission/runs/pulse_record.hpp"
#include "mission/runs/summary_inputs.hpp"

namespace despin::ground {

// One recorded MissionForecast (docs/forecast.md, "The forecast the twin keeps").
struct ForecastRow {
  std::uint64_t seq = 0;
  double t_s = 0.0;
  bool valid = false, captured = false;
  double capture_time_s = 0.0, capture_time_sigma_s = 0.0, time_to_capture_s = 0.0, energy_to_capture_J = 0.0;
  double despin_rate_kgm2_s2 = 0.0, coupling_scale = 1.0, coupling_scale_sigma = 0.0, model_error = 0.0;
  double L_kgm2_s = 0.0, capture_L_kgm2_s = 0.0;
  std::uint32_t accepted_measurements = 0;
};

struct RecordedMission {
  std::string target_id;
  std::vector<mission::PulseRecord> records;   // one per pulse seq, in seq order
  Vec3 initial_omega_BN_B_rad_s = Vec3::Zero(); // first TwinState
  Vec3 initial_L_N_kgm2_s = Vec3::Zero();
  Vec3 final_omega_BN_B_rad_s = Vec3::Zero();   // the end state (end_of_run, or the last one)
  Vec3 final_L_N_kgm2_s = Vec3::Zero();
  std::string scenario_text;                    // last ScenarioAnnouncement of the target ("" if none)
  std::vector<ForecastRow> forecasts;           // the twin's MissionForecasts, as recorded
  std::uint64_t twin_states = 0, aim_commands = 0, pulse_results = 0;
  std::uint64_t deadline_misses = 0;            // pulses the twin did not apply (real time)
  std::uint64_t repeats = 0;                    // samples of a (topic, seq) already joined: counted once
  bool truncated = false;                       // no end_of_run state: the recording was cut short
};

// target_id "" = the target of the first TwinState. Throws std::runtime_error when the
// recording holds no TwinState of that target, a payload does not decode, or the streams have
// a gap (mission::PulseJoinError: "PulseResult 73 missing").
RecordedMission mission_from_recording(const mcap::Reader& recording, const std::string& target_id = "");
// Several files of one recording in order (a restarted recorder's: docs/faults.md), joined as one.
RecordedMission mission_from_recording(const std::vector<const mcap::Reader*>& files, const std::string& target_id = "");

// Writes OUT/pulses.csv, OUT/summary.json, the plots and (when recorded) OUT/forecast.csv. `in` carries what the scenario
// fixes (rep_rate_hz, efficiency_total, capture_rate_rad_s); the initial and final ω and
// L are taken from the recording.
void write_recorded_report(const RecordedMission& mission, mission::SummaryInputs in, const std::string& out_dir);
// OUT/forecast.csv: one row per recorded MissionForecast, in recording order.
void write_forecast_csv(const std::vector<ForecastRow>& rows, const std::string& path);

}  // namespace despin::ground
