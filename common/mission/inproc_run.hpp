// The pulse cycle of DESIGN §1 with the cores wired directly in one process
// (`despin run --mode inproc`). The distributed run wires the same cores over DDS.
#pragma once

#include <functional>
#include <vector>

#include "mission/core_configs.hpp"
#include "mission/mission_summary.hpp"
#include "mission/pulse_record.hpp"

namespace despin::mission {

// Closed-loop runs (scenario `resync` with a policy other than none, issue 7): the twin's
// estimate against the plant's truth, one row per pulse (the state just before it).
struct ResyncRecord {
  uint64_t seq = 0;
  double t_s = 0.0;
  Vec3 omega_true_B_rad_s = Vec3::Zero();
  Vec3 omega_twin_B_rad_s = Vec3::Zero();
  double rate_error_rel = 0.0;        // |ω_twin − ω_true| / |ω_true|
  double attitude_error_rad = 0.0;    // angle of q_twin⁻¹ q_true
  double coupling_scale = 1.0;        // k̂
  double coupling_scale_sigma = 0.0;  // √P_kk
  double omega_sigma_rad_s = 0.0;     // √(trace P_ωω / 3)
  uint32_t measurements = 0;          // delivered at this pulse
};

struct ResyncStats {
  EstimatorCounters estimator;
  PlantCounters plant;
  uint64_t file_delivered = 0;  // from resync.measurement_csv_path
  double true_coupling_scale = 1.0;
};

struct InprocResult {
  std::vector<PulseRecord> records;  // closed loop: the plant's truth (what really happened)
  SummaryInputs summary_inputs;
  std::vector<ResyncRecord> resync;  // closed loop only
  ResyncStats resync_stats;          // closed loop only
};

using ProgressFn = std::function<void(uint64_t done, uint64_t total)>;

// Merit-map pictures (paper Figs. 2, 6, 8) at chosen pulses: OUT/maps/<seq>_<map>.png for
// the merit (and the filtered merit in robust mode) and the ΔL_x, ΔL_y, ΔL_z maps, with the
// earlier pulses' aim points overlaid and the current aim as a red cross.
struct MapPictureRequest {
  std::vector<uint64_t> seqs;
  std::string dir;
};

// Runs the pulse cycle until `stop` says so.
InprocResult run_inproc(const scenario::LoadedScenario& scn, const TargetModel& model,
                        const StopRule& stop, uint64_t seed, const ProgressFn& progress = {},
                        const MapPictureRequest* pictures = nullptr);

// Writes the pictures of `maps` for pulse `seq` (used by run_inproc and the services).
void write_map_pictures(const optimise::MeritMaps& maps, bool robust, uint64_t seq,
                        const std::vector<Vec3>& earlier_aims_B_m,
                        const optimise::AimDecision& aim, const std::string& dir);

// One pulse of the cycle, shared with the distributed tracer: the tracer input for
// twin state + aim + disturbance.
trace::PulseInput pulse_input(const TwinState& state, const optimise::AimDecision& aim,
                              const trace::Disturbance& dist, const Vec3& laser_position_N_m);

// Fills a record from the state before the pulse, the aim and the pulse's result.
PulseRecord make_record(const TwinState& state, const optimise::AimDecision& aim,
                        const trace::PulseOutput* result);

}  // namespace despin::mission
