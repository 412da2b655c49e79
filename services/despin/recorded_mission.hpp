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

struct RecordedMission {
  std::string target_id;
  std::vector<mission::PulseRecord> records;   // one per pulse seq, in seq order
  Vec3 initial_omega_BN_B_rad_s = Vec3::Zero(); // first TwinState
  Vec3 initial_L_N_kgm2_s = Vec3::Zero();
  Vec3 final_omega_BN_B_rad_s = Vec3::Zero();   // the end state (end_of_run, or the last one)
  Vec3 final_L_N_kgm2_s = Vec3::Zero();
  std::string scenario_text;                    // last ScenarioAnnouncement of the target ("" if none)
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

// Writes OUT/pulses.csv, OUT/summary.json and the plots. `in` carries what the scenario
// fixes (rep_rate_hz, efficiency_total, capture_rate_rad_s); the initial and final ω and
// L are taken from the recording.
void write_recorded_report(const RecordedMission& mission, mission::SummaryInputs in, const std::string& out_dir);

}  // namespace despin::ground
