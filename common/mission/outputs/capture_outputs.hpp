// The outputs of a whole de-spin (`despin run --until-capture`, docs/forecast.md):
// summary.json's figures and forecast_error block, pulses.csv streamed row by row (every pulse
// or the first pulse of every revolution), and despin_curve.png (|ω| and the transverse rate
// over days, the one-revolution extrapolation line, the exact windows and their model error).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mission/runs/capture_run.hpp"
#include "mission/runs/exact_window.hpp"

namespace despin::mission {

// pulses.csv written as the run goes: PATH.partial, renamed to PATH by finish() (also after an
// interrupted run: the rows of what ran). Throws std::runtime_error naming the path.
class StreamingPulsesCsv {
 public:
  explicit StreamingPulsesCsv(std::string path);
  ~StreamingPulsesCsv();  // without finish(): removes the partial file
  StreamingPulsesCsv(const StreamingPulsesCsv&) = delete;
  StreamingPulsesCsv& operator=(const StreamingPulsesCsv&) = delete;
  void add(const PulseRecord& r);
  void finish();
  uint64_t rows() const { return rows_; }

 private:
  std::string path_, partial_;
  std::FILE* f_ = nullptr;
  uint64_t rows_ = 0;
};

// The mission figures (stable keys, docs/forecast.md "summary.json of a whole de-spin").
nlohmann::json capture_summary_json(const CaptureResult& r);
// The forecast_error block: every window, and the largest errors over them.
nlohmann::json forecast_error_json(const std::vector<ExactWindow>& windows);
// The one-revolution linear extrapolation (the paper's method) in days; < 0 when the first
// revolution did not reduce the spin.
double extrapolated_despin_days(const CaptureResult& r);

void write_despin_curve_plot(const CaptureResult& r, const std::vector<ExactWindow>& windows,
                             const std::string& path);

}  // namespace despin::mission
