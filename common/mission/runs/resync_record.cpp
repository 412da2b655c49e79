#include "mission/runs/resync_record.hpp"

namespace despin::mission {

ResyncRecord resync_row(const TwinState& twin, const TwinState& truth, const EstimateFigures& e,
                        uint32_t measurements) {
  ResyncRecord r;
  r.seq = twin.seq;
  r.t_s = twin.t_s;
  r.omega_true_B_rad_s = truth.omega_BN_B_rad_s;
  r.omega_twin_B_rad_s = twin.omega_BN_B_rad_s;
  r.rate_error_rel = (twin.omega_BN_B_rad_s - truth.omega_BN_B_rad_s).norm() / truth.omega_BN_B_rad_s.norm();
  r.attitude_error_rad = twin.q_BN.angularDistance(truth.q_BN);
  r.coupling_scale = e.coupling_scale;
  r.coupling_scale_sigma = e.coupling_scale_sigma;
  r.omega_sigma_rad_s = e.omega_sigma_rad_s;
  r.measurements = measurements;
  return r;
}

}  // namespace despin::mission
