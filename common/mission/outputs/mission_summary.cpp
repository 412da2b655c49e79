#include "mission/outputs/mission_summary.hpp"

#include <algorithm>
#include <cmath>

namespace despin::mission {

namespace {
nlohmann::json vec_json(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }
}  // namespace

MissionSummary summarise(const std::vector<PulseRecord>& records, const SummaryInputs& in) {
  MissionSummary s;
  for (const auto& r : records) {
    if (r.held) {
      ++s.pulses_held;
    } else {
      ++s.pulses_fired;
    }
    s.energy_fired_J += r.energy_fired_J;
    s.energy_clipped_J += r.energy_clipped_J;
    s.energy_on_target_J += r.energy_on_target_J;
    s.energy_restricted_J += r.energy_restricted_J;
    s.energy_missed_J += r.energy_missed_J;
    s.delta_L_N_kgm2_s += r.delta_L_N_kgm2_s;
  }
  s.sim_time_s = static_cast<double>(records.size()) / in.rep_rate_hz;

  const double w0 = in.initial_omega_BN_B_rad_s.norm();
  s.initial_L_kgm2_s = in.initial_L_N_kgm2_s.norm();
  // The capture rate scales the initial momentum: exact for a spin about a principal axis.
  s.capture_L_kgm2_s = w0 > 0.0 ? s.initial_L_kgm2_s * in.capture_rate_rad_s / w0 : 0.0;
  s.spin_period_s = w0 > 0.0 ? 2.0 * M_PI / w0 : 0.0;
  s.revolutions = s.spin_period_s > 0.0 ? s.sim_time_s / s.spin_period_s : 0.0;

  const Vec3 axis_N = s.initial_L_kgm2_s > 0.0 ? Vec3(in.initial_L_N_kgm2_s / s.initial_L_kgm2_s)
                                               : Vec3::UnitZ();
  const double dL_axis = s.delta_L_N_kgm2_s.dot(axis_N);
  const double dL_trans = (s.delta_L_N_kgm2_s - dL_axis * axis_N).norm();
  if (s.revolutions > 0.0) {
    s.delta_L_z_per_rev_kgm2_s = dL_axis / s.revolutions;
    s.transverse_delta_L_per_rev_kgm2_s = dL_trans / s.revolutions;
    s.energy_on_target_per_rev_J = s.energy_on_target_J / s.revolutions;
  }
  // Linear extrapolation of the simulated span, as the paper does (§5.2).
  if (dL_axis < 0.0 && s.sim_time_s > 0.0) {
    const double rate_kgm2_s2 = -dL_axis / s.sim_time_s;
    s.despin_time_estimate_days =
        (s.initial_L_kgm2_s - s.capture_L_kgm2_s) / rate_kgm2_s2 / 86400.0;
  } else {
    s.despin_time_estimate_days = -1.0;
  }
  if (s.sim_time_s > 0.0) {
    s.mean_power_W = s.energy_on_target_J / (in.efficiency_total * s.sim_time_s);
    s.mean_power_fired_W = s.energy_fired_J / (in.efficiency_total * s.sim_time_s);
  }

  // Transverse rate: the part of ω_B off the initial spin axis in B.
  const Vec3 spin_axis_B = w0 > 0.0 ? Vec3(in.initial_omega_BN_B_rad_s / w0) : Vec3::UnitZ();
  auto transverse_deg_s = [&](const Vec3& w) {
    return (w - w.dot(spin_axis_B) * spin_axis_B).norm() * 180.0 / M_PI;
  };
  for (const auto& r : records) {
    s.max_transverse_rate_deg_s = std::max(s.max_transverse_rate_deg_s, transverse_deg_s(r.omega_BN_B_rad_s));
  }
  s.max_transverse_rate_deg_s =
      std::max(s.max_transverse_rate_deg_s, transverse_deg_s(in.final_omega_BN_B_rad_s));
  s.omega_final_B_rad_s = in.final_omega_BN_B_rad_s;
  s.final_rate_deg_s = in.final_omega_BN_B_rad_s.norm() * 180.0 / M_PI;
  return s;
}

nlohmann::json to_json(const MissionSummary& s) {
  nlohmann::json j;
  j["pulses_fired"] = s.pulses_fired;
  j["pulses_held"] = s.pulses_held;
  j["sim_time_s"] = s.sim_time_s;
  j["spin_period_s"] = s.spin_period_s;
  j["revolutions"] = s.revolutions;
  j["energy_fired_J"] = s.energy_fired_J;
  j["energy_clipped_J"] = s.energy_clipped_J;
  j["energy_on_target_J"] = s.energy_on_target_J;
  j["energy_restricted_J"] = s.energy_restricted_J;
  j["energy_missed_J"] = s.energy_missed_J;
  j["energy_on_target_per_rev_J"] = s.energy_on_target_per_rev_J;
  j["delta_L_N_kgm2_s"] = vec_json(s.delta_L_N_kgm2_s);
  j["delta_L_z_per_rev_kgm2_s"] = s.delta_L_z_per_rev_kgm2_s;
  j["transverse_delta_L_per_rev_kgm2_s"] = s.transverse_delta_L_per_rev_kgm2_s;
  j["initial_L_kgm2_s"] = s.initial_L_kgm2_s;
  j["capture_L_kgm2_s"] = s.capture_L_kgm2_s;
  if (s.despin_time_estimate_days >= 0.0) {
    j["despin_time_estimate_days"] = s.despin_time_estimate_days;
  } else {
    j["despin_time_estimate_days"] = nullptr;  // spin not decreasing: no finite estimate
  }
  j["mean_power_W"] = s.mean_power_W;
  j["mean_power_fired_W"] = s.mean_power_fired_W;
  j["omega_final_B_rad_s"] = vec_json(s.omega_final_B_rad_s);
  j["final_rate_deg_s"] = s.final_rate_deg_s;
  j["max_transverse_rate_deg_s"] = s.max_transverse_rate_deg_s;
  return j;
}

}  // namespace despin::mission
