// One row of a mission: the state before pulse seq, what was aimed, what the pulse did.
#pragma once

#include <cstdint>

#include "physics/units.hpp"

namespace despin::mission {

struct PulseRecord {
  uint64_t seq = 0;
  double t_s = 0.0;
  Vec3 omega_BN_B_rad_s = Vec3::Zero();  // before the pulse
  Vec3 L_N_kgm2_s = Vec3::Zero();        // before the pulse
  bool held = false;                     // no pulse: optimiser or field of regard held fire
  Vec3 aim_dir_N = Vec3::Zero();         // the optimiser's commanded aim (steering may fire elsewhere)
  Vec3 aim_point_B_m = Vec3::Zero();
  Vec3 delta_L_N_kgm2_s = Vec3::Zero();
  Vec3 delta_L_B_kgm2_s = Vec3::Zero();
  Vec3 delta_p_N_Ns = Vec3::Zero();
  double energy_fired_J = 0.0;
  double energy_clipped_J = 0.0;
  double energy_on_target_J = 0.0;
  double energy_restricted_J = 0.0;
  double energy_missed_J = 0.0;
  int hits = 0;
  double peak_fluence_J_cm2 = 0.0;
  double mean_cm_Ns_J = 0.0;
};

}  // namespace despin::mission
