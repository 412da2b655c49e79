// Default values for the optional scenario fields (documented in scenario.proto and
// docs/scenario-format.md) and path resolution.
#pragma once

#include <cstdint>
#include <string>

#include "scenario/scenario.pb.h"

namespace despin::scenario {

namespace defaults {
inline constexpr const char* kMaterialLibraryPath = "materials.pbtxt";  // beside the scenario
inline constexpr double kMeshScale = 1.0;
inline constexpr double kM2 = 1.0;
inline constexpr int kRaysPerPulse = 20000;
inline constexpr double kSuperGaussianOrder = 4.0;
inline constexpr double kTableHalfExtent = 2.0;      // units of w
inline constexpr double kLaserPositionX_m = -80.0;   // laser at (−80, 0, 0) m in N
inline constexpr double kJitterTau_s = 0.1;
inline constexpr double kPositionTau_s = 10.0;
inline constexpr const char* kMeritExpression = "1e-3*Lz + 1e5*(Lx^2 + Ly^2)";  // FOM_2
inline constexpr int kMapResolution = 128;
inline constexpr int kCandidates = 8;
inline constexpr double kErosionJitterMultiple = 2.0;
inline constexpr double kLowpassJitterMultiple = 1.0;
inline constexpr double kTimeScale = 1.0;
inline constexpr double kCaptureRate_deg_s = 4.0;
inline constexpr double kMaxDuration_s = 30.0 * 86400.0;  // 30 days
inline constexpr const char* kOutputDir = "out";
// The operator console's alarm limits (scenario.proto AlarmLimits, docs/console.md).
inline constexpr double kAlarmTransverseRate_deg_s = 1.0;
inline constexpr std::uint64_t kAlarmDeadlineMisses = 10;
inline constexpr double kAlarmSilentHeartbeats = 2.0;
inline constexpr std::uint64_t kAlarmRecorderDrops = 0;
inline constexpr double kAlarmOmegaRising_deg_s = 0.01;
}  // namespace defaults

// Fills every absent optional field with its default and makes paths absolute: file paths
// (material library, mesh, profile table) against the scenario file's directory, run.output_dir
// against the working directory. Defaults derived from other fields (jitter.time_step_s =
// 1 / laser.rep_rate_hz) are filled only when that field is valid; validation reports it
// otherwise. `source_path` is the absolute scenario path.
void fill_defaults(Scenario& s, const std::string& source_path);

}  // namespace despin::scenario
