#include "mission/runs/exact_window.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

#include "forecast/response_builder.hpp"
#include "mission/runs/pulse_sources.hpp"

namespace despin::mission {
namespace {

struct PhaseSums {
  Vec3 dL_N = Vec3::Zero();
  double energy_on_target_J = 0.0;
};

// n pulses of `source` from `start`, with the twin's integrator between them.
PhaseSums fire(PulseSource& source, const TwinConfig& cfg, const TwinState& start, uint64_t n) {
  TwinConfig c = cfg;
  c.initial.q_BN = start.q_BN;
  c.initial.omega_BN_B = start.omega_BN_B_rad_s;
  TwinCore twin(c);
  PhaseSums sums;
  for (uint64_t i = 0; i < n; ++i) {
    TwinState s = twin.state();
    s.seq += start.seq;
    s.t_s += start.t_s;
    const PulseRecord r = source.pulse(s);
    sums.dL_N += r.delta_L_N_kgm2_s;
    sums.energy_on_target_J += r.energy_on_target_J;
    twin.step(r.delta_L_N_kgm2_s);
  }
  return sums;
}

}  // namespace

ExactWindow run_exact_window(const scenario::LoadedScenario& scn, const TargetModel& model,
                             forecast::RollModel& response, const TwinState& start,
                             const ExactWindowOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  ExactWindow w;
  w.start_seq = start.seq;
  w.start_t_s = start.t_s;
  w.start_q_BN = start.q_BN;
  w.start_omega_BN_B_rad_s = start.omega_BN_B_rad_s;
  const double rate = start.omega_BN_B_rad_s.norm();
  w.rate_deg_s = rate * 180.0 / M_PI;
  if (!(rate > 0.0)) return w;
  const double dt_s = 1.0 / scn.rep_rate_hz;
  const double period_s = 2.0 * M_PI / rate;
  w.pulses_per_phase = std::max<uint64_t>(1, static_cast<uint64_t>(std::llround(period_s / dt_s)));
  w.phases = std::max(1, static_cast<int>(std::ceil(static_cast<double>(o.min_samples) / w.pulses_per_phase)));
  w.axis_N = start.L_N_kgm2_s.normalized();
  const forecast::ViewAngles start_angles = response.angles(start.q_BN);  // in the model's spin frame
  w.view_elevation_deg = start_angles.elevation_rad * 180.0 / M_PI;
  w.roll_deg = start_angles.roll_rad * 180.0 / M_PI;
  const Vec3 z_S_N = response.spin_frame().attitude_SN(start.q_BN) * Vec3::UnitZ();
  w.nutation_deg = std::atan2(z_S_N.cross(w.axis_N).norm(), z_S_N.dot(w.axis_N)) * 180.0 / M_PI;
  const TwinConfig cfg = twin_config(scn, model);

  ExactPulseSource exact_source(scn, model, o.seed, start.seq);
  PhaseSums exact, modelled;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::vector<Vec3> per_phase;
  for (int p = 0; p < w.phases; ++p) {
    // The start moved on by p/P of a pulse interval, torque-free.
    physics::RigidBody rb({cfg.inertia_B_kgm2, cfg.max_step_angle_rad});
    rb.reset({start.q_BN, start.omega_BN_B_rad_s});
    rb.propagate(dt_s * p / w.phases);
    TwinState s = start;
    s.q_BN = rb.state().q_BN;
    s.omega_BN_B_rad_s = rb.state().omega_BN_B;
    exact_source.reset();
    const PhaseSums e = fire(exact_source, cfg, s, w.pulses_per_phase);
    // The model picks its lattice from this phase's own coming revolution (pulse_sources.hpp),
    // from the one the mission reads (hysteresis).
    ModelPulseSource model_source(response, scn, &cfg, o.model_lattice_in_use);
    const PhaseSums m = fire(model_source, cfg, s, w.pulses_per_phase);
    w.model_lattice = std::max(w.model_lattice, static_cast<int>(model_source.lattice()));
    w.sweep_deg = std::max(w.sweep_deg, model_source.last_sweep_rad() * 180.0 / M_PI);
    exact.dL_N += e.dL_N;
    exact.energy_on_target_J += e.energy_on_target_J;
    modelled.dL_N += m.dL_N;
    modelled.energy_on_target_J += m.energy_on_target_J;
    per_phase.push_back(e.dL_N);
    const double axial = e.dL_N.dot(w.axis_N);
    lo = std::min(lo, axial);
    hi = std::max(hi, axial);
  }
  w.revolutions = w.phases * w.pulses_per_phase * dt_s / period_s;
  w.exact_dL_per_rev_N_kgm2_s = exact.dL_N / w.revolutions;
  w.model_dL_per_rev_N_kgm2_s = modelled.dL_N / w.revolutions;
  w.exact_axial_per_rev_kgm2_s = w.exact_dL_per_rev_N_kgm2_s.dot(w.axis_N);
  w.model_axial_per_rev_kgm2_s = w.model_dL_per_rev_N_kgm2_s.dot(w.axis_N);
  const double scale = std::abs(w.exact_axial_per_rev_kgm2_s);
  const double norm = w.exact_dL_per_rev_N_kgm2_s.norm();
  const Vec3 diff = w.model_dL_per_rev_N_kgm2_s - w.exact_dL_per_rev_N_kgm2_s;
  if (scale > 0.0) {
    w.axial_error = w.model_axial_per_rev_kgm2_s / w.exact_axial_per_rev_kgm2_s - 1.0;
    w.phase_spread = (hi - lo) / (scale * w.revolutions / w.phases);
  }
  if (norm > 0.0) {
    w.transverse_error = (diff - diff.dot(w.axis_N) * w.axis_N).norm() / norm;
    w.component_error_N = diff / norm;
    if (w.phases > 1) {
      // Per phase, ΔL per revolution: sum / (revolutions per phase).
      const double revs_per_phase = w.revolutions / w.phases;
      Vec3 var = Vec3::Zero();
      for (const Vec3& e : per_phase) var += (e / revs_per_phase - w.exact_dL_per_rev_N_kgm2_s).cwiseAbs2();
      var /= (w.phases - 1.0);
      w.exact_phase_sem_N = var.cwiseSqrt() / std::sqrt(static_cast<double>(w.phases)) / norm;
    }
  }
  w.exact_energy_on_target_per_rev_J = exact.energy_on_target_J / w.revolutions;
  w.model_energy_on_target_per_rev_J = modelled.energy_on_target_J / w.revolutions;
  w.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return w;
}

}  // namespace despin::mission
