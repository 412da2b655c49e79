// Jitter generator core: the pointing and position disturbances of pulse k (docs/architecture.md step 2).
// Every value is a pure function of (seed, k): OU processes on counter-based noise.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "physics/ou_process.hpp"
#include "trace/ablation_tracer.hpp"

namespace despin::mission {

struct JitterConfig {
  physics::OuConfig angle_1;            // [rad]
  physics::OuConfig angle_2;            // [rad]
  physics::OuConfig servicer_position;  // [m], each of x, y, z in N
  physics::OuConfig target_position;    // [m]
  double rep_rate_hz = 50.0;
  uint64_t seed = 1;
};

class JitterCore {
 public:
  explicit JitterCore(JitterConfig cfg);
  void reset();
  trace::Disturbance at(uint64_t seq);
  const JitterConfig& config() const { return cfg_; }
  // Per-axis pointing RMS seen by the optimiser [rad]: beam jitter and the position
  // uncertainties of servicer and target at `range_m`, added in quadrature.
  double pointing_rms_rad(double range_m) const;

 private:
  JitterConfig cfg_;
  std::array<std::unique_ptr<physics::OuProcess>, 8> processes_;
};

}  // namespace despin::mission
