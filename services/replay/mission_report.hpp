// Rebuilds a mission's pulse table from a recording, so a replayed or archived run can be
// analysed later (`despin report FILE.mcap --out DIR`): TwinState, AimCommand and
// PulseResult messages of one target are joined by pulse seq into mission::PulseRecord
// rows with the field mapping of mission::make_record, and written as pulses.csv,
// summary.json and the plots by the mission library's writers.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mcap/reader.hpp"
#include "mission/mission_summary.hpp"
#include "mission/pulse_record.hpp"

namespace despin::ground {

struct RecordedMission {
  std::string target_id;
  std::vector<mission::PulseRecord> records;   // one per pulse seq, in seq order
  Vec3 initial_omega_BN_B_rad_s = Vec3::Zero(); // first TwinState
  Vec3 initial_L_N_kgm2_s = Vec3::Zero();
  Vec3 final_omega_BN_B_rad_s = Vec3::Zero();   // last TwinState (end_of_run when present)
  Vec3 final_L_N_kgm2_s = Vec3::Zero();
  std::string scenario_text;                    // last ScenarioAnnouncement of the target ("" if none)
  std::uint64_t twin_states = 0, aim_commands = 0, pulse_results = 0;
  std::uint64_t states_without_aim = 0;         // pulses whose AimCommand was not recorded
};

// target_id "" = the target of the first TwinState. Throws std::runtime_error when the
// recording holds no TwinState of that target or a payload does not decode.
RecordedMission mission_from_recording(const mcap::Reader& recording, const std::string& target_id = "");

// Writes OUT/pulses.csv, OUT/summary.json and the plots. `in` carries what the scenario
// fixes (rep_rate_hz, efficiency_total, capture_rate_rad_s); the initial and final ω and
// L are taken from the recording.
void write_recorded_report(const RecordedMission& mission, mission::SummaryInputs in, const std::string& out_dir);

}  // namespace despin::ground
