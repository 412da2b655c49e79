// The pulse fields that PulseResult (the onboard prediction) and PlantTruth (the truth) share,
// copied between a trace::PulseOutput and either sample in one place. Doubles are copied as is
// (bit-identical across DDS).
#pragma once

#include <array>

#include "trace/ablation_tracer.hpp"

namespace despin::services::wire_detail {

inline std::array<double, 3> arr(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
inline Vec3 vec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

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
