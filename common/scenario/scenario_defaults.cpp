// Scenario defaults and path resolution.
#include "scenario/scenario_defaults.hpp"

#include <cmath>
#include <filesystem>

#include "scenario/text_file.hpp"

namespace despin::scenario {
namespace {

void default_tau(JitterAngle* a, double tau_s) {
  if (!a->has_tau_s()) a->set_tau_s(tau_s);
}

// Resync defaults (docs/resync.md), filled only when the scenario has a `resync` block so scenarios
// without one resolve (and hash) exactly as before.
void fill_resync_defaults(Resync* r, const std::string& dir) {
  if (!r->measurement_csv_path().empty())
    r->set_measurement_csv_path(resolve_against(dir, r->measurement_csv_path()));
  PlantTruth* t = r->mutable_plant();
  if (!t->has_coupling_scale()) t->set_coupling_scale(1.0);
  if (!t->has_inertia_scale()) t->set_inertia_scale(1.0);
  Ekf* e = r->mutable_ekf();
  if (!e->has_sigma_attitude_rad()) e->set_sigma_attitude_rad(0.1);
  if (!e->has_sigma_omega_rad_s()) e->set_sigma_omega_rad_s(0.2);
  if (!e->has_sigma_coupling_scale()) e->set_sigma_coupling_scale(0.5);
  if (!e->has_initial_coupling_scale()) e->set_initial_coupling_scale(1.0);
  if (!e->has_q_attitude_rad_sqrt_s()) e->set_q_attitude_rad_sqrt_s(1e-9);
  if (!e->has_q_omega_rad_s_sqrt_s()) e->set_q_omega_rad_s_sqrt_s(1e-10);
  if (!e->has_q_coupling_scale_sqrt_s()) e->set_q_coupling_scale_sqrt_s(0.0);
  if (!e->has_gate_probability()) e->set_gate_probability(0.9999);
  if (!e->has_history_s()) e->set_history_s(5.0);
}

}  // namespace

void fill_defaults(Scenario& s, const std::string& source_path) {
  namespace fs = std::filesystem;
  const std::string dir = fs::path(source_path).parent_path().string();

  if (s.name().empty()) s.set_name(fs::path(source_path).stem().string());
  if (s.material_library_path().empty()) s.set_material_library_path(defaults::kMaterialLibraryPath);
  s.set_material_library_path(resolve_against(dir, s.material_library_path()));

  Target* t = s.mutable_target();
  if (!t->mesh_path().empty()) t->set_mesh_path(resolve_against(dir, t->mesh_path()));
  if (!t->has_mesh_scale()) t->set_mesh_scale(defaults::kMeshScale);
  if (!t->has_center_of_mass_b_m()) t->mutable_center_of_mass_b_m();  // origin
  if (t->initial_attitude().attitude_case() == Attitude::ATTITUDE_NOT_SET)
    t->mutable_initial_attitude()->mutable_q_bn()->set_w(1.0);  // identity
  if (t->initial_rate_case() == Target::INITIAL_RATE_NOT_SET)
    t->mutable_omega_bn_b_rad_s();  // at rest

  Laser* l = s.mutable_laser();
  if (!l->has_m2()) l->set_m2(defaults::kM2);
  if (!l->has_rays_per_pulse()) l->set_rays_per_pulse(defaults::kRaysPerPulse);
  BeamProfile* p = l->mutable_profile();
  if (p->kind() == PROFILE_SUPER_GAUSSIAN && !p->has_super_gaussian_order())
    p->set_super_gaussian_order(defaults::kSuperGaussianOrder);
  if (p->kind() == PROFILE_TABULATED) {
    if (!p->has_table_half_extent()) p->set_table_half_extent(defaults::kTableHalfExtent);
    if (!p->table_path().empty()) p->set_table_path(resolve_against(dir, p->table_path()));
  }

  Geometry* g = s.mutable_geometry();
  if (!g->has_laser_position_n_m()) g->mutable_laser_position_n_m()->set_x(defaults::kLaserPositionX_m);

  Jitter* j = s.mutable_jitter();
  default_tau(j->mutable_angle_1(), defaults::kJitterTau_s);
  default_tau(j->mutable_angle_2(), defaults::kJitterTau_s);
  const double rep = l->rep_rate_hz();
  if (!j->has_time_step_s() && std::isfinite(rep) && rep > 0.0) j->set_time_step_s(1.0 / rep);
  for (PositionUncertainty* u : {s.mutable_servicer_position(), s.mutable_target_position()})
    if (!u->has_tau_s()) u->set_tau_s(defaults::kPositionTau_s);

  Optimiser* o = s.mutable_optimiser();
  if (!o->has_merit_expression()) o->set_merit_expression(defaults::kMeritExpression);
  if (!o->has_map_resolution()) o->set_map_resolution(defaults::kMapResolution);
  if (!o->has_candidates()) o->set_candidates(defaults::kCandidates);
  if (!o->has_erosion_jitter_multiple())
    o->set_erosion_jitter_multiple(defaults::kErosionJitterMultiple);
  if (!o->has_lowpass_jitter_multiple())
    o->set_lowpass_jitter_multiple(defaults::kLowpassJitterMultiple);
  if (!o->has_hold_without_gain()) o->set_hold_without_gain(false);

  if (s.has_resync()) fill_resync_defaults(s.mutable_resync(), dir);

  Run* r = s.mutable_run();
  if (!r->has_time_scale()) r->set_time_scale(defaults::kTimeScale);
  if (!r->has_capture_rate_deg_s()) r->set_capture_rate_deg_s(defaults::kCaptureRate_deg_s);
  if (!r->has_max_duration_s()) r->set_max_duration_s(defaults::kMaxDuration_s);
  if (r->output_dir().empty()) r->set_output_dir(defaults::kOutputDir);
  r->set_output_dir(absolute_path(r->output_dir()));

  AlarmLimits* a = s.mutable_alarms();
  if (!a->has_transverse_rate_deg_s()) a->set_transverse_rate_deg_s(defaults::kAlarmTransverseRate_deg_s);
  if (!a->has_deadline_misses()) a->set_deadline_misses(defaults::kAlarmDeadlineMisses);
  if (!a->has_silent_heartbeats()) a->set_silent_heartbeats(defaults::kAlarmSilentHeartbeats);
  if (!a->has_recorder_drops()) a->set_recorder_drops(defaults::kAlarmRecorderDrops);
  if (!a->has_omega_rising_deg_s()) a->set_omega_rising_deg_s(defaults::kAlarmOmegaRising_deg_s);
}

}  // namespace despin::scenario
