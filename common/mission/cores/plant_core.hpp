// The truth world of a closed-loop run (docs/resync.md): the target as it really is (its own inertia,
// initial state and coupling scale) and the sensors that measure it. No DDS: the same class
// runs in the in-process closed loop and inside despin-plant.
//
// Sensors sample the true state just before a pulse, at the first pulse instant of each
// sampling period (period 1 / rate_hz), and deliver the measurement latency_s later (at the
// first pulse instant at or after t + latency). Noise is Gaussian from a seeded generator,
// so a run is reproducible.
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "mission/cores/rotation_measurement.hpp"
#include "mission/cores/twin_core.hpp"

namespace despin::mission {

struct SensorSpec {
  double rate_hz = 0.0;                 // 0 = off
  double sigma = 0.0;                   // rad/s, rad or s (per axis)
  double latency_s = 0.0;
  Vec3 bias = Vec3::Zero();             // rate sensor only [rad/s]
  double outlier_probability = 0.0;     // rate sensor only
  double outlier_sigma_multiple = 0.0;  // gross error size per axis, in sigma
};

struct PlantConfig {
  TwinConfig truth;              // true inertia and initial state
  double coupling_scale = 1.0;   // true ΔL = scale · traced ΔL (the material's real response)
  SensorSpec rate, attitude, spin_period;
  uint64_t seed = 1;
};

struct PlantCounters {
  uint64_t sampled = 0, delivered = 0, outliers_injected = 0;
};

class PlantCore {
 public:
  explicit PlantCore(PlantConfig cfg);
  TwinState state() const { return body_.state(); }
  const PlantConfig& config() const { return cfg_; }
  const PlantCounters& counters() const { return counters_; }

  // Samples the sensors due at the current pulse instant (call once per pulse, before step).
  void sample();
  // Measurements whose delivery time has come by mission time t_s, in delivery order.
  std::vector<RotationMeasurement> deliver(double t_s);
  // Pulse `seq`: applies coupling_scale × the ΔL traced on the true state, then propagates.
  void step(const Vec3& traced_delta_L_N_kgm2_s);

 private:
  bool due(const SensorSpec& s, uint64_t seq) const;
  void queue(RotationMeasurement m, double latency_s);

  PlantConfig cfg_;
  TwinCore body_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  struct Queued {
    double deliver_s;
    RotationMeasurement m;
  };
  std::deque<Queued> queue_;  // sorted by delivery time
  uint64_t next_id_ = 0;
  PlantCounters counters_;
};

}  // namespace despin::mission
