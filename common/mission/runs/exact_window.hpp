// An exact window of a long run (docs/forecast.md, "The model's honesty"): from a state of
// the mission, the exact pulse cycle and the response model each fire the same pulses for
// whole revolutions, and their ΔL are compared. One revolution's exact ΔL depends on where its
// pulses fall in azimuth (±1.2 % on DMSP for a quarter-pulse shift), so a window is P
// revolutions started at the phases p/P of a pulse interval (the state propagated torque-free
// by p/P · Δt first), P = ceil(min_samples / pulses per revolution): every window samples the
// azimuth at ≥ min_samples points, and the spread of the P exact revolutions is reported.
#pragma once

#include <cstdint>

#include "forecast/roll_model.hpp"
#include "mission/cores/core_configs.hpp"

namespace despin::mission {

struct ExactWindowOptions {
  int min_samples = 1520;  // pulses per window, at least one revolution per phase
  uint64_t seed = 0;       // the jitter of the exact pulses, drawn from the window's first pulse on
  // The lookup lattice the mission's model reads at the window's start: the window's model starts
  // from it, so that a lattice kept by hysteresis (forecast::Lattice) is the one measured.
  size_t model_lattice_in_use = 0;
};

struct ExactWindow {
  uint64_t start_seq = 0;
  double start_t_s = 0.0;
  double rate_deg_s = 0.0;       // |ω| at the start
  // The start state itself, so that a window can be re-run from it (e.g. with --set):
  Quat start_q_BN = Quat::Identity();
  Vec3 start_omega_BN_B_rad_s = Vec3::Zero();
  double nutation_deg = 0.0;        // angle between L and z_S (the spin frame's axis) at the start
  int phases = 0;
  uint64_t pulses_per_phase = 0;
  double revolutions = 0.0;      // total, all phases
  Vec3 axis_N = Vec3::UnitZ();   // L direction at the start
  double view_elevation_deg = 0.0;  // the laser's elevation over x_S-y_S (spin frame) at the start
  double roll_deg = 0.0;            // the attitude's roll about the line of sight at the start
  double sweep_deg = 0.0;           // roll or elevation swept over a revolution (the largest phase's)
  int model_lattice = 0;            // the model's lookup lattice (RollModel::for_sweep; the largest)
  Vec3 exact_dL_per_rev_N_kgm2_s = Vec3::Zero();
  Vec3 model_dL_per_rev_N_kgm2_s = Vec3::Zero();
  double exact_axial_per_rev_kgm2_s = 0.0;  // along axis_N
  double model_axial_per_rev_kgm2_s = 0.0;
  double axial_error = 0.0;       // model / exact − 1 along the axis
  // The error of the vector ΔL per revolution, both means over the same P phase-shifted starts
  // (identical pulse times), as fractions of |exact ΔL per revolution| (docs/forecast.md):
  Vec3 component_error_N = Vec3::Zero();  // (model − exact) per component of N
  double transverse_error = 0.0;          // |part of (model − exact) across axis_N|
  double phase_spread = 0.0;      // (max − min) of the phases' exact axial ΔL / |mean|
  // The exact mean's own uncertainty per component: the standard deviation of the P phases'
  // exact ΔL / √P, as a fraction of |exact ΔL| (0 with one phase).
  Vec3 exact_phase_sem_N = Vec3::Zero();
  double exact_energy_on_target_per_rev_J = 0.0, model_energy_on_target_per_rev_J = 0.0;
  double wall_s = 0.0;
};

// Keeps nothing: builds its own exact cycle (a fresh optimiser, jitter and steering) per call.
ExactWindow run_exact_window(const scenario::LoadedScenario& scn, const TargetModel& model,
                             forecast::RollModel& response, const TwinState& start,
                             const ExactWindowOptions& options);

}  // namespace despin::mission
