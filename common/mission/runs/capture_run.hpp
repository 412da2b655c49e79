// The whole de-spin (`despin run --until-capture`, docs/forecast.md): pulse after pulse from a
// PulseSource (the response model, or the exact cycle with --exact), each ΔL applied and the
// body propagated torque-free by the twin's own integrator between pulses. Nothing per pulse is
// kept: rows go to the callbacks as they happen, the de-spin curve keeps one point per
// revolution. Stops at the capture rate, at the mission-time limit, when |L| has not decreased
// over a whole stall window (the model is stationary, so such a target never reaches capture),
// or when asked to (Ctrl-C: the totals of what ran, marked incomplete).
#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "mission/cores/core_configs.hpp"
#include "mission/runs/pulse_record.hpp"
#include "mission/runs/pulse_sources.hpp"
#include "mission/runs/summary_inputs.hpp"

namespace despin::mission {

struct CaptureProgress {
  uint64_t pulses = 0;
  double sim_time_s = 0.0;
  double rate_deg_s = 0.0;
  double fraction = 0.0;  // of the way to the end: max(L decrease / needed decrease, t / limit)
};

struct CaptureOptions {
  StopRule stop;                  // max_pulses = the mission-time limit; capture rate
  double stall_window_s = 86400;  // > 0: stop when |L| did not decrease over this span
  // Called with the state before the pulse at which the decrease of |L| first reaches each of
  // these fractions of the decrease to capture (ascending, in [0, 1)); e.g. exact windows.
  std::vector<double> window_fractions;
  std::function<void(const TwinState&)> on_window;
  std::function<void(const PulseRecord&)> on_pulse;       // every pulse
  std::function<void(const PulseRecord&)> on_revolution;  // the first pulse of every revolution
  std::function<void(const CaptureProgress&)> progress;   // every 4096 pulses and at the end
  // Polled every 1024 pulses and after every exact window; a cell build polls it itself
  // (ResponseModelOptions::stop_requested) and ends the run before the pulse that needed it.
  const std::atomic<bool>* stop_requested = nullptr;
};

struct CurvePoint {
  double t_s = 0.0;
  double rate_deg_s = 0.0;        // |ω|
  double transverse_deg_s = 0.0;  // ω off the initial spin axis in B
};

struct CaptureResult {
  // captured | mission_time_limit | spin_not_decreasing | interrupted | cell_limit (the model's
  // cells built reached their limit: runs/run_stopped.hpp)
  std::string stop_reason;
  std::string stop_detail;  // for a stop inside a pulse: what was stopped ("" otherwise)
  bool captured = false;
  bool complete = true;     // false when interrupted
  uint64_t pulses = 0, pulses_fired = 0, pulses_held = 0, revolutions = 0;
  double sim_time_s = 0.0;
  double energy_fired_J = 0.0, energy_on_target_J = 0.0, energy_restricted_J = 0.0;
  double energy_missed_J = 0.0, energy_clipped_J = 0.0;
  Vec3 delta_L_N_kgm2_s = Vec3::Zero();
  double max_transverse_rate_deg_s = 0.0;
  // The first revolution alone: what the one-revolution extrapolation of the paper uses.
  double first_revolution_s = 0.0;
  Vec3 first_revolution_delta_L_N_kgm2_s = Vec3::Zero();
  double first_revolution_energy_on_target_J = 0.0;
  SummaryInputs summary_inputs;  // initial and final state, rate, efficiency, capture rate
  std::vector<CurvePoint> curve;  // the start of every revolution, then the final state
};

CaptureResult run_until_capture(TwinCore& twin, PulseSource& source, const scenario::LoadedScenario& scn,
                                const CaptureOptions& options);

}  // namespace despin::mission
