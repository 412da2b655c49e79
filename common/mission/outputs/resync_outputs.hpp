// Outputs of a closed-loop run (docs/resync.md): OUT/resync.csv (the twin's estimate against the
// plant's truth, one row per pulse), OUT/resync_rate_error.png (log10 of the relative rate
// error over time) and OUT/resync_k.png (k̂ ± 1σ and the true k over time).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mission/runs/resync_record.hpp"

namespace despin::mission {

extern const char* const kResyncCsvHeader;
void write_resync_csv(const std::vector<ResyncRecord>& rows, const std::string& path);
void write_resync_plots(const std::vector<ResyncRecord>& rows, double true_coupling_scale,
                        const std::string& out_dir);
// Counters and final figures, for summary.json ("resync" object).
nlohmann::json resync_json(const std::vector<ResyncRecord>& rows, const ResyncStats& stats);

}  // namespace despin::mission
