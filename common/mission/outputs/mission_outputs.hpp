// Writes a run's outputs: OUT/summary.json, OUT/pulses.csv and the PNG plots.
// Files are written to a temporary name and renamed, so a failed run leaves no half file.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mission/runs/pulse_record.hpp"

namespace despin::mission {

// pulses.csv: one row per pulse, every double with 17 significant digits (round-trip exact,
// so two runs can be compared bit for bit). Columns: see kPulsesCsvHeader.
extern const char* const kPulsesCsvHeader;
// One row of pulses.csv, with its newline.
std::string pulses_csv_row(const PulseRecord& r);
void write_pulses_csv(const std::vector<PulseRecord>& records, const std::string& path);
std::vector<PulseRecord> read_pulses_csv(const std::string& path);  // throws with file:line

void write_summary_json(const nlohmann::json& summary, const std::string& path);

// omega.png (ω_B − ω_B(0) components over time, mdeg/s) and delta_L.png (ΔL_B per pulse over time).
void write_mission_plots(const std::vector<PulseRecord>& records, const std::string& out_dir);

// Writes `text` to `path` atomically (temporary file + rename); throws naming the path.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace despin::mission
