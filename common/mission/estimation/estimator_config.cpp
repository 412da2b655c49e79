#include "mission/estimation/estimator_config.hpp"

#include "mission/cores/core_configs.hpp"

namespace despin::mission {

ResyncPolicy resync_policy(const scenario::LoadedScenario& scn) {
  if (!scn.proto.has_resync()) return ResyncPolicy::kNone;
  switch (scn.proto.resync().policy()) {
    case scenario::RESYNC_RESET: return ResyncPolicy::kReset;
    case scenario::RESYNC_FILTER: return ResyncPolicy::kFilter;
    default: return ResyncPolicy::kNone;
  }
}

EstimatorConfig estimator_config(const scenario::LoadedScenario& scn, const TargetModel& model) {
  const TwinConfig t = twin_config(scn, model);
  EstimatorConfig c;
  c.policy = resync_policy(scn);
  c.inertia_B_kgm2 = t.inertia_B_kgm2;
  c.initial = t.initial;
  c.rep_rate_hz = t.rep_rate_hz;
  c.max_step_angle_rad = t.max_step_angle_rad;
  if (scn.proto.has_resync()) {
    const auto& e = scn.proto.resync().ekf();
    c.initial_coupling_scale = e.initial_coupling_scale();
    c.sigma_attitude_rad = e.sigma_attitude_rad();
    c.sigma_omega_rad_s = e.sigma_omega_rad_s();
    c.sigma_coupling_scale = e.sigma_coupling_scale();
    c.q_attitude_rad_sqrt_s = e.q_attitude_rad_sqrt_s();
    c.q_omega_rad_s_sqrt_s = e.q_omega_rad_s_sqrt_s();
    c.q_coupling_scale_sqrt_s = e.q_coupling_scale_sqrt_s();
    c.gate_probability = e.gate_probability();
    c.history_s = e.history_s();
  }
  return c;
}

}  // namespace despin::mission
