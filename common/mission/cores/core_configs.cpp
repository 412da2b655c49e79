#include "mission/cores/core_configs.hpp"

#include <cmath>

namespace despin::mission {

TwinConfig twin_config(const scenario::LoadedScenario& scn, const TargetModel& model) {
  TwinConfig c;
  c.inertia_B_kgm2 = model.inertia_B_kgm2();
  c.initial = scn.initial_state;
  c.rep_rate_hz = scn.rep_rate_hz;
  return c;
}

JitterConfig jitter_config(const scenario::LoadedScenario& scn, uint64_t seed) {
  JitterConfig c;
  c.angle_1 = scn.jitter_1;
  c.angle_2 = scn.jitter_2;
  c.servicer_position = scn.servicer_position;
  c.target_position = scn.target_position;
  c.rep_rate_hz = scn.rep_rate_hz;
  c.seed = seed;
  return c;
}

optimise::OptimiserConfig optimiser_config(const scenario::LoadedScenario& scn) {
  const auto& o = scn.proto.optimiser();
  optimise::OptimiserConfig c;
  c.merit_expression = o.merit_expression();
  c.map_resolution = o.map_resolution();
  c.candidates = o.candidates();
  c.robust = o.robust();
  c.erosion_jitter_multiple = o.erosion_jitter_multiple();
  c.lowpass_jitter_multiple = o.lowpass_jitter_multiple();
  c.hold_without_gain = o.hold_without_gain();
  c.map_packets = o.map_packets();
  c.candidate_rays = o.candidate_rays();
  JitterCore jitter(jitter_config(scn, 0));
  c.jitter_rms_rad = jitter.pointing_rms_rad(scn.laser_position_N_m.norm());
  return c;
}

BeamSteeringConfig beam_steering_config(const scenario::LoadedScenario& scn) {
  const auto& p = scn.proto.pointing();
  constexpr double kUrad = 1e-6;
  BeamSteeringConfig c;
  c.boresight_N = (-scn.laser_position_N_m).normalized();
  c.bias_1_rad = p.bias_1_urad() * kUrad;
  c.bias_2_rad = p.bias_2_urad() * kUrad;
  c.resolution_rad = p.resolution_urad() * kUrad;
  c.max_slew_rad = p.max_slew_urad() * kUrad;
  c.field_of_regard_rad = p.field_of_regard_deg() * M_PI / 180.0;
  return c;
}

physics::BeamConfig fired_beam_config(const scenario::LoadedScenario& scn) {
  return fired_beam(scn.beam, scn.proto.pointing().range_error_m());
}

StopRule stop_rule(const scenario::LoadedScenario& scn) {
  const auto& run = scn.proto.run();
  StopRule r;
  const double f = scn.rep_rate_hz;
  const double w0 = scn.initial_state.omega_BN_B.norm();
  r.capture_rate_rad_s = run.capture_rate_deg_s() * M_PI / 180.0;
  switch (run.stop_case()) {
    case scenario::Run::kPulses:
      r.max_pulses = run.pulses();
      break;
    case scenario::Run::kRevolutions:
      // One revolution of the initial spin = 2π/|ω0| seconds (paper: 7.6 s, 380 pulses).
      r.max_pulses = static_cast<uint64_t>(std::llround(run.revolutions() * 2.0 * M_PI / w0 * f));
      break;
    case scenario::Run::kDurationS:
      r.max_pulses = static_cast<uint64_t>(std::llround(run.duration_s() * f));
      break;
    case scenario::Run::kUntilCapture:
    case scenario::Run::STOP_NOT_SET:
      r.until_capture = true;
      r.max_pulses = static_cast<uint64_t>(std::llround(run.max_duration_s() * f));
      break;
  }
  return r;
}

PlantConfig plant_config(const scenario::LoadedScenario& scn, const TargetModel& model, uint64_t seed) {
  PlantConfig c;
  c.truth = twin_config(scn, model);
  c.seed = seed;
  if (!scn.proto.has_resync()) return c;
  const auto& r = scn.proto.resync();
  const auto& p = r.plant();
  c.coupling_scale = p.coupling_scale();
  if (p.has_inertia_b_kgm2()) {
    const auto& t = p.inertia_b_kgm2();
    c.truth.inertia_B_kgm2 << t.ixx(), t.ixy(), t.ixz(), t.ixy(), t.iyy(), t.iyz(), t.ixz(), t.iyz(), t.izz();
  } else {
    c.truth.inertia_B_kgm2 *= p.inertia_scale();
  }
  const auto& o = p.initial_omega_offset_b_rad_s();
  c.truth.initial.omega_BN_B = (1.0 + p.initial_rate_error_fraction()) * c.truth.initial.omega_BN_B +
                               Vec3(o.x(), o.y(), o.z());
  c.rate.rate_hz = r.rate().rate_hz();
  c.rate.sigma = r.rate().sigma_rad_s();
  c.rate.latency_s = r.rate().latency_s();
  c.rate.bias = Vec3(r.rate().bias_b_rad_s().x(), r.rate().bias_b_rad_s().y(), r.rate().bias_b_rad_s().z());
  c.rate.outlier_probability = r.rate().outlier_probability();
  c.rate.outlier_sigma_multiple = r.rate().outlier_sigma_multiple();
  c.attitude.rate_hz = r.attitude().rate_hz();
  c.attitude.sigma = r.attitude().sigma_rad();
  c.attitude.latency_s = r.attitude().latency_s();
  c.spin_period.rate_hz = r.spin_period().rate_hz();
  c.spin_period.sigma = r.spin_period().sigma_s();
  c.spin_period.latency_s = r.spin_period().latency_s();
  return c;
}

}  // namespace despin::mission
