// Ornstein–Uhlenbeck disturbances with exact discretisation (docs/physics.md, paper Eq. 10 fixed):
//   x_{n+1} = e^{−Δt/τ} x_n + σ √(1 − e^{−2Δt/τ}) N(0,1),   x_0 ~ N(0, σ²) (stationary).
// The N(0,1) draw for step n comes from a counter-based generator keyed by (seed, stream, n),
// so the value at any step is a pure function of (seed, stream, n): whoever asks first, in
// whatever order, gets the same number.
#pragma once

#include <cstdint>

namespace despin::physics {

// Standard normal draw that is a pure function of (seed, stream, n).
double counter_normal(uint64_t seed, uint64_t stream, uint64_t n);

struct OuConfig {
  double sigma = 0.0;      // stationary RMS (unit of the process: rad, m, ...) ≥ 0
  double tau_s = 1.0;      // correlation time > 0
  double dt_s = 0.02;      // process time step > 0
};

// One scalar OU process. value_at_step(n) is O(1) when steps are asked in increasing order
// (the usual case) and recomputed from step 0 otherwise.
class OuProcess {
 public:
  OuProcess(OuConfig cfg, uint64_t seed, uint64_t stream);
  double value_at_step(uint64_t n);
  // Value at time t ≥ 0: the step n = floor(t / dt + 1e-9).
  double value_at_time(double t_s);
  const OuConfig& config() const { return cfg_; }

 private:
  OuConfig cfg_;
  uint64_t seed_, stream_;
  double decay_, drive_;
  uint64_t n_ = 0;
  double x_ = 0.0;
  bool started_ = false;
};

}  // namespace despin::physics
