// The forecast the twin keeps (docs/forecast.md, "The forecast the twin keeps"): when the
// de-spin will reach the capture rate, from the twin's current estimate. The twin's pulses are
// its onboard predictions at nominal coupling (the tracer on the twin's own state); the last
// revolution of them gives the nominal de-spin rate d|L|/dt, the coupling-scale estimate k̂
// scales it, and the time to capture is the |L| still to remove over that rate:
//
//   T = (|L| − L_capture) / (k̂ · r_nominal),   σ_T = T · σ_k / k̂  (first order in σ_k),
//
// with L_capture = |L| · ω_capture / |ω| (the capture rate about the current spin axis). The
// energy to capture is the fired energy per second of that revolution times T. The model error
// is the relative change of r_nominal between the last two revolutions: how far the
// per-revolution response has moved, which the constant-rate extrapolation ignores. No DDS.
#pragma once

#include <cstdint>
#include <deque>

#include "mission/cores/twin_core.hpp"

namespace despin::mission {

struct ForecastConfig {
  double capture_rate_rad_s = 0.0;
  double rep_rate_hz = 50.0;
};

struct MissionForecastFigures {
  uint64_t seq = 0;
  double t_s = 0.0;
  bool valid = false;     // a whole revolution of pulses seen (and de-spinning)
  bool captured = false;  // |ω| at or below the capture rate already
  double capture_time_s = 0.0, capture_time_sigma_s = 0.0, time_to_capture_s = 0.0;
  double energy_to_capture_J = 0.0;
  double despin_rate_kgm2_s2 = 0.0;  // k̂ · nominal d|L|/dt (< 0 when de-spinning)
  double coupling_scale = 1.0, coupling_scale_sigma = 0.0;
  double model_error = 0.0;  // |r_last − r_previous| / |r_last|, 0 until two revolutions
  double L_kgm2_s = 0.0, capture_L_kgm2_s = 0.0;
};

class MissionForecaster {
 public:
  explicit MissionForecaster(ForecastConfig cfg);
  // The pulse applied on state `before` with the nominal (k = 1) ΔL in N and the energy fired
  // (0 if held). Keeps two revolutions at the current spin rate.
  void add_pulse(const TwinState& before, const Vec3& delta_L_N_kgm2_s, double energy_fired_J);
  MissionForecastFigures forecast(const TwinState& estimate, double coupling_scale,
                                  double coupling_scale_sigma) const;

 private:
  struct Pulse {
    double t_s;
    Vec3 dL_N;
    double energy_J;
  };
  ForecastConfig cfg_;
  std::deque<Pulse> pulses_;  // at most two revolutions (of the current spin period)
};

}  // namespace despin::mission
