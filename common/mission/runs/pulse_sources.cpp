#include "mission/runs/pulse_sources.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "physics/rigid_body.hpp"

#include "mission/runs/pulse_join.hpp"

namespace despin::mission {

namespace {

// The larger of the roll and elevation ranges of a set of view angles.
struct Sweep {
  double roll_lo = 0.0, roll_hi = 0.0, el_lo = 0.0, el_hi = 0.0;
  bool any = false;
  void add(const forecast::ViewAngles& a) {
    if (!any) {
      roll_lo = roll_hi = a.roll_rad;
      el_lo = el_hi = a.elevation_rad;
      any = true;
    }
    roll_lo = std::min(roll_lo, a.roll_rad);
    roll_hi = std::max(roll_hi, a.roll_rad);
    el_lo = std::min(el_lo, a.elevation_rad);
    el_hi = std::max(el_hi, a.elevation_rad);
  }
  double size() const { return std::max(roll_hi - roll_lo, el_hi - el_lo); }
};

}  // namespace

ModelPulseSource::ModelPulseSource(forecast::RollModel& model, const scenario::LoadedScenario& scn,
                                   const TwinConfig* twin, size_t lattice_in_use)
    : model_(model), pulse_energy_J_(scn.beam.pulse_energy_J), dt_s_(1.0 / scn.rep_rate_hz),
      lattice_(std::min(lattice_in_use, model.lattices() - 1)) {
  if (twin != nullptr) twin_ = *twin;
}

void ModelPulseSource::pin(const TwinState& state) {
  const forecast::Lattice& l = model_.lattice(lattice_);
  const forecast::ViewAngles c = centre(state);
  // The attitude circles around alignment when the revolution's centre is nearer to it than the
  // last revolution swept: then its offset's direction turns through the tie's sectors (a still
  // attitude does not circle, not even at alignment).
  circling_ = std::hypot(c.roll_rad, c.elevation_rad) < last_sweep_;
  if (l.interpolate) {
    pinned_ = false;
    return;
  }
  const double mean_roll_rad = c.roll_rad, mean_el_rad = c.elevation_rad;
  const double step_r = l.roll_units * model_.roll_unit_rad(), step_e = l.elevation_units * model_.elevation_unit_rad();
  if (pinned_ && std::abs(mean_roll_rad - model_.cell_roll_rad(pin_k_)) <= 0.6 * step_r &&
      std::abs(mean_el_rad - model_.cell_elevation_rad(pin_j_)) <= 0.6 * step_e) {
    return;  // still near enough the pinned cell
  }
  std::tie(pin_k_, pin_j_) = model_.nearest_cell(mean_roll_rad, mean_el_rad, lattice_);
  pinned_ = true;
}

forecast::ViewAngles ModelPulseSource::centre(const TwinState& state) const {
  // The centre of the sweep: z_S (the spin frame's axis) cones about L, so the attitude with z_S
  // along L (its roll and elevation depend only on where z_S points in N: response_builder.hpp).
  const forecast::SpinFrame& f = model_.spin_frame();
  const Vec3 L = state.L_N_kgm2_s.norm() > 0.0 ? Vec3(state.L_N_kgm2_s.normalized())
                                               : Vec3(f.attitude_SN(state.q_BN) * Vec3::UnitZ());
  return model_.angles(f.attitude_BN(Quat::FromTwoVectors(Vec3::UnitZ(), L)));
}

void ModelPulseSource::choose(double sweep_rad) {
  last_sweep_ = sweep_rad;
  const size_t l = model_.for_sweep(sweep_rad, lattice_);
  if (started_ && l != lattice_) ++switches_;
  lattice_ = l;
}

PulseRecord ModelPulseSource::pulse(const TwinState& state) {
  PulseRecord r;
  r.seq = state.seq;
  r.t_s = state.t_s;
  r.omega_BN_B_rad_s = state.omega_BN_B_rad_s;
  r.L_N_kgm2_s = state.L_N_kgm2_s;
  const forecast::ViewAngles a = model_.angles(state.q_BN);
  const double rate = state.omega_BN_B_rad_s.norm();
  if (!started_) {
    if (twin_ && model_.lattices() > 1 && rate > 0.0) {
      // The coming revolution, torque-free, at the pulse times.
      physics::RigidBody rb({twin_->inertia_B_kgm2, twin_->max_step_angle_rad});
      rb.reset({state.q_BN, state.omega_BN_B_rad_s});
      const uint64_t n = std::min<uint64_t>(1'000'000, static_cast<uint64_t>(std::ceil(2.0 * M_PI / (rate * dt_s_))));
      Sweep s;
      for (uint64_t i = 0; i < n; ++i) {
        s.add(model_.angles(rb.state().q_BN));
        rb.propagate(dt_s_);
      }
      choose(s.size());
    }
    pin(state);
    started_ = true;
    roll_lo_ = roll_hi_ = a.roll_rad;
    el_lo_ = el_hi_ = a.elevation_rad;
  }
  roll_lo_ = std::min(roll_lo_, a.roll_rad);
  roll_hi_ = std::max(roll_hi_, a.roll_rad);
  el_lo_ = std::min(el_lo_, a.elevation_rad);
  el_hi_ = std::max(el_hi_, a.elevation_rad);
  angle_rad_ += rate * dt_s_;
  // Near the aligned attitude the response follows the sector of this pulse's own offset
  // (forecast::TieSectors), and so it does out in the rings while the attitude circles around
  // alignment; elsewhere on a hold lattice, the pinned cell.
  const bool tie = (!model_.lattice(lattice_).interpolate && model_.near_tie(a)) || (circling_ && model_.in_rings(a));
  const forecast::PulseResponse p = tie       ? model_.at_tie(a, lattice_)
                                    : pinned_ ? model_.at_cell(a, pin_k_, pin_j_, lattice_)
                                              : model_.at(a, lattice_);
  if (angle_rad_ >= 2.0 * M_PI) {  // a revolution has passed: its sweep picks the next lattice
    angle_rad_ -= 2.0 * M_PI;
    choose(std::max(roll_hi_ - roll_lo_, el_hi_ - el_lo_));
    pin(state);
    roll_lo_ = roll_hi_ = a.roll_rad;
    el_lo_ = el_hi_ = a.elevation_rad;
  }
  r.held = !(p.fired > 0.0);
  if (r.held) return r;
  r.delta_L_B_kgm2_s = p.delta_L_B_kgm2_s;
  r.delta_L_N_kgm2_s = state.q_BN * p.delta_L_B_kgm2_s;
  r.delta_p_N_Ns = state.q_BN * p.delta_p_B_Ns;
  r.energy_fired_J = pulse_energy_J_ * p.fired;
  r.energy_on_target_J = p.energy_on_target_J;
  r.energy_restricted_J = p.energy_restricted_J;
  r.energy_missed_J = std::max(0.0, r.energy_fired_J - p.energy_on_target_J - p.energy_restricted_J);
  return r;
}

ExactPulseSource::ExactPulseSource(const scenario::LoadedScenario& scn, const TargetModel& model, uint64_t seed,
                                   uint64_t jitter_seq_offset)
    : jitter_(jitter_config(scn, seed)),
      jitter_seq_offset_(jitter_seq_offset),
      optimiser_(model.scene(), scn.materials, model.tracer(), optimiser_config(scn)),
      firing_(scn, model),
      laser_position_N_m_(scn.laser_position_N_m) {}

void ExactPulseSource::reset() {
  optimiser_.reset();
  firing_.reset();
}

PulseRecord ExactPulseSource::pulse(const TwinState& state) {
  const trace::Disturbance dist = jitter_.at(state.seq - std::min(state.seq, jitter_seq_offset_));
  const optimise::AimDecision aim =
      optimiser_.step({state.seq, state.q_BN, state.omega_BN_B_rad_s, laser_position_N_m_});
  const auto result = firing_.fire(state, aim, dist);
  return make_record(state, aim, result ? &*result : nullptr);
}

}  // namespace despin::mission
