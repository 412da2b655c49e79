// What a run hands to the mission summary besides its pulse records: the initial and final
// state and the scenario figures the summary needs (outputs/mission_summary.hpp).
#pragma once

#include "physics/units.hpp"

namespace despin::mission {

struct SummaryInputs {
  Vec3 initial_omega_BN_B_rad_s = Vec3::Zero();
  Vec3 initial_L_N_kgm2_s = Vec3::Zero();
  Vec3 final_omega_BN_B_rad_s = Vec3::Zero();  // after the last pulse and its interval
  Vec3 final_L_N_kgm2_s = Vec3::Zero();
  double rep_rate_hz = 50.0;
  double efficiency_total = 0.2;
  double capture_rate_rad_s = 0.0;
};

}  // namespace despin::mission
