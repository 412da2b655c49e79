#include "wire/sample_checks.hpp"

#include <cmath>
#include <initializer_list>

#include "scenario/fnv_hash.hpp"

namespace despin::services {

namespace {

template <size_t N>
bool finite(const std::array<double, N>& a) {
  for (double v : a)
    if (!std::isfinite(v)) return false;
  return true;
}
bool finite(std::initializer_list<double> values) {
  for (double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}
template <size_t N>
bool unit(const std::array<double, N>& a) {
  double n2 = 0.0;
  for (double v : a) n2 += v * v;
  return std::abs(std::sqrt(n2) - 1.0) <= kUnitNormTolerance;
}
// The checks every pulse-cycle sample shares, in the order the reasons are judged.
Rejection frame(const std::string& got_target, const std::string& target_id, uint64_t seq, SeqWindow w) {
  if (got_target != target_id) return "wrong_target";
  if (seq < w.first || seq > w.last) return "unexpected_seq";
  return std::nullopt;
}

}  // namespace

Rejection check_twin_state(const despin::TwinState& s, const std::string& target_id, SeqWindow seqs) {
  if (!finite(s.q_BN_wxyz()) || !finite(s.omega_BN_B_rad_s()) || !finite(s.L_N_kgm2_s()) ||
      !finite({s.t_s(), s.rotational_energy_J(), s.coupling_scale(), s.coupling_scale_sigma(),
               s.omega_sigma_rad_s()})) {
    return "non_finite";
  }
  if (!unit(s.q_BN_wxyz())) return "non_unit";
  return frame(s.target_id(), target_id, s.seq(), seqs);
}

Rejection check_aim(const despin::AimCommand& a, const std::string& target_id, SeqWindow seqs) {
  if (!finite(a.aim_dir_N()) || !finite(a.aim_point_B_m()) || !finite({a.t_s(), a.merit()})) {
    // A held aim carries no direction, but a NaN in it is still not a sample we trust.
    return "non_finite";
  }
  if (!a.hold_fire() && !unit(a.aim_dir_N())) return "non_unit";
  return frame(a.target_id(), target_id, a.seq(), seqs);
}

Rejection check_disturbance(const despin::PointingDisturbance& d, const std::string& target_id, SeqWindow seqs) {
  if (!finite(d.servicer_offset_N_m()) || !finite(d.target_offset_N_m()) ||
      !finite({d.t_s(), d.jitter_angle_1_rad(), d.jitter_angle_2_rad()})) {
    return "non_finite";
  }
  return frame(d.target_id(), target_id, d.seq(), seqs);
}

Rejection check_pulse(const despin::PulseResult& r, const std::string& target_id, SeqWindow seqs) {
  if (!finite(r.delta_p_N_Ns()) || !finite(r.delta_p_B_Ns()) || !finite(r.delta_L_N_kgm2_s()) ||
      !finite(r.delta_L_B_kgm2_s()) ||
      !finite({r.t_s(), r.energy_fired_J(), r.energy_clipped_J(), r.energy_on_target_J(),
               r.energy_restricted_J(), r.energy_missed_J(), r.peak_fluence_J_cm2(), r.mean_cm_Ns_J()})) {
    return "non_finite";
  }
  return frame(r.target_id(), target_id, r.seq(), seqs);
}

Rejection check_measurement(const despin::RotationMeasurement& m, const std::string& target_id) {
  if (!finite({m.t_s()}) || (m.has_omega() && (!finite(m.omega_BN_B_rad_s()) || !finite(m.omega_cov_rad2_s2()))) ||
      (m.has_attitude() && (!finite(m.q_BN_wxyz()) || !finite(m.attitude_cov_rad2()))) ||
      (m.has_period() && !finite({m.spin_period_s(), m.period_sigma_s()}))) {
    return "non_finite";
  }
  if (m.has_attitude() && !unit(m.q_BN_wxyz())) return "non_unit";
  if (m.target_id() != target_id) return "wrong_target";
  return std::nullopt;
}

Rejection check_merit_map(const despin::MeritMap& m, const std::string& target_id) {
  const uint64_t n = m.n();
  if (n > 65535 || m.merit().size() != n * n || m.valid().size() != n * n) return "oversized";
  if (!finite({m.t_s(), m.pixel_pitch_rad()})) return "non_finite";
  for (float v : m.merit())
    if (std::isnan(v)) return "non_finite";  // +inf is a legitimate "not aimable" merit
  if (m.target_id() != target_id) return "wrong_target";
  return std::nullopt;
}

Rejection check_plant_truth(const despin::PlantTruth& t, const std::string& target_id, SeqWindow seqs) {
  if (!finite(t.q_BN_wxyz()) || !finite(t.omega_BN_B_rad_s()) || !finite(t.L_N_kgm2_s()) ||
      !finite(t.delta_p_N_Ns()) || !finite(t.delta_L_N_kgm2_s()) || !finite(t.delta_L_B_kgm2_s()) ||
      !finite({t.t_s(), t.coupling_scale(), t.energy_fired_J(), t.energy_on_target_J(), t.mean_cm_Ns_J()})) {
    return "non_finite";
  }
  if (!unit(t.q_BN_wxyz())) return "non_unit";
  return frame(t.target_id(), target_id, t.seq(), seqs);
}

Rejection check_announcement(const despin::ScenarioAnnouncement& a) {
  if (scenario::fnv1a_64(a.scenario_text()) != a.scenario_hash()) return "scenario_hash";
  return std::nullopt;
}

Rejection check_run_control(const despin::RunControl& c, const std::string& target_id, RunControlState state) {
  if (!target_id.empty() && c.target_id() != target_id) return "wrong_target";
  switch (c.command()) {
    case despin::RUN_START: return std::nullopt;
    // A service that joins late takes the latched PAUSE or RESUME as its start.
    case despin::RUN_PAUSE: return state.paused ? Rejection("not_allowed") : Rejection();
    case despin::RUN_RESUME: return state.started && !state.paused ? Rejection("not_allowed") : Rejection();
    case despin::RUN_STOP: return std::nullopt;
    case despin::RUN_HOLD_FIRE: return state.started && state.fire_held ? Rejection("not_allowed") : Rejection();
    case despin::RUN_RELEASE_FIRE: return state.started && !state.fire_held ? Rejection("not_allowed") : Rejection();
  }
  return "not_allowed";  // an enum value this build does not know
}

}  // namespace despin::services
