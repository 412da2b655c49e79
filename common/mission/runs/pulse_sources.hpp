// Where a long run's pulses come from (docs/forecast.md): the response model (a grid lookup
// at the view direction of the state) or the exact pulse cycle (jitter, optimiser, firing
// chain: the cores of the in-process run, in the same order). Both turn the twin's state
// before pulse k into pulse k's record; the caller applies its ΔL and propagates exactly.
#pragma once

#include <memory>
#include <optional>

#include "forecast/roll_model.hpp"
#include "mission/cores/core_configs.hpp"
#include "mission/cores/firing_chain.hpp"
#include "mission/runs/pulse_record.hpp"

namespace despin::mission {

class PulseSource {
 public:
  virtual ~PulseSource() = default;
  // Pulse state.seq on `state` (call in seq order): its record, held or fired.
  virtual PulseRecord pulse(const TwinState& state) = 0;
};

// The model's response at the state's attitude, rotated into N. Energy fired is the pulse
// energy × the interpolated firing fraction; what is neither on target nor on restricted faces
// is booked as missed (the grid does not split clipping from misses).
//
// The lookup lattice (forecast::RollModel::for_sweep, with the lattices' hysteresis from the
// one in use) follows how far the attitude's roll and
// view elevation swept over the last revolution (|ω| · Δt summed to 2π); before the first
// revolution has passed, over the coming one, propagated torque-free from the first state
// (with the twin's inertia; without a TwinConfig, lattice 0 until a revolution has passed).
// On a nearest-cell lattice the cell is pinned for a whole revolution: the one nearest the
// centre of the attitude's sweep (z_B along L: L_N gives its roll and elevation), chosen at the
// revolution's start and kept until that centre is 0.6 of a step away. (A per-pulse nearest
// cell switches at the nutation frequency where the attitude sits on a cell boundary, and that
// forcing pumped DMSP's nutation by 0.03° a day: docs/forecast.md.) Within the model's tie
// radius of the aligned attitude (forecast::TieSectors) a pulse on a hold lattice reads instead
// the tie cell of its own attitude's offset direction: there the exact response changes with
// that direction pulse by pulse (and the exact cycle pumps the nutation, as the tie cells do).
// On a revolution whose attitude circles around alignment — the revolution's centre nearer to
// it than the last revolution swept — every pulse within the rings' outer radius reads the
// tie cells and rings (on any lattice): its offset's direction turns through the sectors.
class ModelPulseSource : public PulseSource {
 public:
  // Keeps a reference to the model: it must outlive the source. lattice_in_use: the lattice a
  // source reading on from here would hold (e.g. a mission's, for an exact window at its state):
  // the first choice keeps it while the model's hysteresis does (RollModel::for_sweep).
  ModelPulseSource(forecast::RollModel& model, const scenario::LoadedScenario& scn, const TwinConfig* twin = nullptr,
                   size_t lattice_in_use = 0);
  PulseRecord pulse(const TwinState& state) override;
  size_t lattice() const { return lattice_; }  // the one in use
  double last_sweep_rad() const { return last_sweep_; }
  uint64_t switches() const { return switches_; }  // lattice changes after the first choice

 private:
  void choose(double sweep_rad);
  forecast::RollModel& model_;
  double pulse_energy_J_;
  double dt_s_;
  std::optional<TwinConfig> twin_;
  bool started_ = false;
  size_t lattice_ = 0;
  uint64_t switches_ = 0;
  double angle_rad_ = 0.0, last_sweep_ = 0.0;
  double roll_lo_ = 0.0, roll_hi_ = 0.0, el_lo_ = 0.0, el_hi_ = 0.0;
  bool pinned_ = false;
  int pin_k_ = 0, pin_j_ = 0;  // the pinned cell (units)
  bool circling_ = false;  // this revolution reads the tie rings (forecast::TieSectors)
  void pin(const TwinState& state);
  forecast::ViewAngles centre(const TwinState& state) const;  // of the revolution's sweep (z_S along L)
};

// The exact cycle of the in-process run (runs/inproc_run.cpp): jitter k, aim k, fire k.
// The jitter is drawn at step seq − jitter_seq_offset: the OU processes step forward from a
// stationary start, so a window deep in a mission (seq ~ 10⁸) starts its own realisation at
// its first pulse instead of stepping 10⁸ times to reach it.
class ExactPulseSource : public PulseSource {
 public:
  // Keeps references to scn and model: both must outlive the source.
  ExactPulseSource(const scenario::LoadedScenario& scn, const TargetModel& model, uint64_t seed,
                   uint64_t jitter_seq_offset = 0);
  PulseRecord pulse(const TwinState& state) override;
  void reset();

 private:
  JitterCore jitter_;
  uint64_t jitter_seq_offset_;
  optimise::AimOptimiser optimiser_;
  FiringChain firing_;
  Vec3 laser_position_N_m_;
};

}  // namespace despin::mission
