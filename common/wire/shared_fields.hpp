// The fields that samples share, copied in one place: the rotation state of TwinState (the
// twin's) and PlantTruth (the truth's), the pulse of PulseResult (the onboard prediction) and
// PlantTruth. Doubles are copied as is (bit-identical across DDS).
#pragma once

#include <array>

#include <string>

#include "mission/cores/twin_core.hpp"
#include "trace/ablation_tracer.hpp"

namespace despin::services::wire_detail {

inline std::array<double, 3> arr(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 vec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

// seq, t_s, target_id, attitude (w, x, y, z), ω_B, L_N.
template <class Sample>
void write_state_fields(Sample& w, const mission::TwinState& s, const std::string& target_id) {
  w.seq(s.seq);
  w.t_s(s.t_s);
  w.target_id(target_id);
  w.q_BN_wxyz({s.q_BN.w(), s.q_BN.x(), s.q_BN.y(), s.q_BN.z()});
  w.omega_BN_B_rad_s(arr(s.omega_BN_B_rad_s));
  w.L_N_kgm2_s(arr(s.L_N_kgm2_s));
}

template <class Sample>
mission::TwinState read_state_fields(const Sample& w) {
  mission::TwinState s;
  s.seq = w.seq();
  s.t_s = w.t_s();
  const auto& q = w.q_BN_wxyz();
  s.q_BN = Quat(q[0], q[1], q[2], q[3]);  // Eigen's (w, x, y, z) constructor: no normalisation
  s.omega_BN_B_rad_s = vec(w.omega_BN_B_rad_s());
  s.L_N_kgm2_s = vec(w.L_N_kgm2_s());
  return s;
}

// Δp_N, ΔL_N, ΔL_B, the energy books, hits, peak fluence, mean c_m.
template <class Sample>
void write_pulse_fields(Sample& w, const trace::PulseOutput& r) {
  w.delta_p_N_Ns(arr(r.delta_p_N_Ns));
  w.delta_L_N_kgm2_s(arr(r.delta_L_N_kgm2_s));
  w.delta_L_B_kgm2_s(arr(r.delta_L_B_kgm2_s));
  w.energy_fired_J(r.energy_fired_J);
  w.energy_clipped_J(r.energy_clipped_J);
  w.energy_on_target_J(r.energy_on_target_J);
  w.energy_restricted_J(r.energy_restricted_J);
  w.energy_missed_J(r.energy_missed_J);
  w.hits(r.hits);
  w.peak_fluence_J_cm2(r.peak_fluence_J_cm2);
  w.mean_cm_Ns_J(r.mean_cm_Ns_J);
}

template <class Sample>
void read_pulse_fields(const Sample& w, trace::PulseOutput& r) {
  r.delta_p_N_Ns = vec(w.delta_p_N_Ns());
  r.delta_L_N_kgm2_s = vec(w.delta_L_N_kgm2_s());
  r.delta_L_B_kgm2_s = vec(w.delta_L_B_kgm2_s());
  r.energy_fired_J = w.energy_fired_J();
  r.energy_clipped_J = w.energy_clipped_J();
  r.energy_on_target_J = w.energy_on_target_J();
  r.energy_restricted_J = w.energy_restricted_J();
  r.energy_missed_J = w.energy_missed_J();
  r.hits = w.hits();
  r.peak_fluence_J_cm2 = w.peak_fluence_J_cm2();
  r.mean_cm_Ns_J = w.mean_cm_Ns_J();
}

}  // namespace despin::services::wire_detail
