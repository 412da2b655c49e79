// One row of a closed-loop run (scenario `resync` with a policy other than none,
// docs/resync.md): the twin's estimate against the plant's truth, the state just before pulse
// seq; and the counters of the run. Both the in-process and the distributed closed loop
// produce them (the distributed one from TwinState and PlantTruth samples).
#pragma once

#include <cstdint>

#include "mission/cores/plant_core.hpp"
#include "mission/estimation/estimate_figures.hpp"

namespace despin::mission {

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
  bool counters_known = true;   // false in distributed runs: estimator and plant counters stay in those processes
};

// The row of pulse `twin.seq`: the twin's state against the truth's at the same pulse.
ResyncRecord resync_row(const TwinState& twin, const TwinState& truth, const EstimateFigures& e,
                        uint32_t measurements);

}  // namespace despin::mission
