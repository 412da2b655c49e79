// The twin's estimator (docs/resync.md): the twin's state corrected from measured
// rotation states, and the coupling scale factor k (measured response over predicted response).
//
// Error-state extended Kalman filter, 7 states: attitude error δθ (rotation vector in B,
// q_true = q̂ ⊗ exp(δθ)), angular velocity ω_BN_B and k. Process model = the twin's own
// prediction: at pulse j the kick ω += k · I⁻¹ (q⁻¹ ΔL_pred,N), then torque-free propagation
// (physics::RigidBody, GL4) to the next pulse; the transition matrix of the propagation is
// taken by finite differences of that same propagator. Measurements (ω, attitude, spin period
// |ω| = 2π/T) are gated by a chi-square test on their innovation (rejections are counted).
// Late measurements are applied at their own time stamps: the filter keeps the last
// `history_s` of pulse intervals (prior state, covariance, predicted ΔL) and re-runs them from
// the measurement's interval with it inserted in time order, so a late measurement gives
// the same estimate as the same measurement on time. Policy kReset overwrites the state with
// each measurement instead (k is not learned); kNone ignores measurements (open loop).
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

#include "mission/cores/rotation_measurement.hpp"
#include "mission/cores/twin_core.hpp"
#include "physics/rigid_body.hpp"

namespace despin::mission {

enum class ResyncPolicy { kNone, kReset, kFilter };

using Cov7 = Eigen::Matrix<double, 7, 7>;

struct EstimatorConfig {
  ResyncPolicy policy = ResyncPolicy::kFilter;
  Mat3 inertia_B_kgm2 = Mat3::Identity();  // the twin's (model) inertia
  physics::RigidBodyState initial;         // the twin's initial state
  double rep_rate_hz = 50.0;
  double max_step_angle_rad = 0.01;
  double initial_coupling_scale = 1.0;
  double sigma_attitude_rad = 0.1;         // initial 1σ
  double sigma_omega_rad_s = 0.2;
  double sigma_coupling_scale = 0.5;
  double q_attitude_rad_sqrt_s = 1e-9;     // random-walk densities
  double q_omega_rad_s_sqrt_s = 1e-10;
  double q_coupling_scale_sqrt_s = 0.0;
  double gate_probability = 0.9999;        // chi-square gate
  double history_s = 5.0;                  // oldest measurement age accepted [s]
};

struct Estimate {
  uint64_t seq = 0;  // the state just before pulse seq
  double t_s = 0.0;
  Quat q_BN = Quat::Identity();
  Vec3 omega_BN_B_rad_s = Vec3::Zero();
  double coupling_scale = 1.0;
  Cov7 P = Cov7::Zero();  // order: δθ (3, rad²), ω (3, rad²/s²), k
};

enum class MeasurementOutcome {
  kAccepted,
  kRejected,  // failed the chi-square gate (an outlier)
  kTooOld,    // older than the history window
  kPending,   // stamped in the future: applied when the twin reaches its time
  kIgnored,   // policy kNone, or nothing measured
};

struct EstimatorCounters {
  uint64_t accepted = 0, rejected = 0, too_old = 0, ignored = 0;
  uint64_t late = 0;     // stamped before the current pulse (applied by re-running history)
  uint64_t replays = 0;  // history re-runs
};

// Inverse of the chi-square CDF with `dof` degrees of freedom at probability p (bisection on
// the regularised lower incomplete gamma function).
double chi_square_quantile(double p, int dof);

class TwinEstimator {
 public:
  explicit TwinEstimator(EstimatorConfig cfg);

  Estimate estimate() const;
  TwinState twin_state() const;  // what the optimiser, jitter and tracer use
  const EstimatorCounters& counters() const { return counters_; }
  const EstimatorConfig& config() const { return cfg_; }

  // Pulse `seq`'s predicted (unscaled, model) angular impulse, zero for a held pulse: kicks
  // by k̂ · ΔL, propagates to the next pulse and applies measurements stamped in between.
  void step(const Vec3& predicted_delta_L_N_kgm2_s);

  // Adds measurements (any order, any arrival delay); re-runs history once from the oldest.
  std::vector<MeasurementOutcome> add(const std::vector<RotationMeasurement>& ms);
  MeasurementOutcome add(const RotationMeasurement& m) { return add(std::vector{m})[0]; }

 private:
  struct X {
    Quat q = Quat::Identity();
    Vec3 w = Vec3::Zero();
    double k = 1.0;
  };
  struct Slot {
    uint64_t seq = 0;
    X x;           // state at t_seq before the measurements stamped at t_seq
    Cov7 P;
    Vec3 dL_N = Vec3::Zero();
  };
  struct Stored {
    RotationMeasurement m;
    uint64_t slot = 0;   // interval [t_slot, t_slot+1) it falls in
    bool at_start = false;  // stamped at the pulse instant (before the kick)
    bool decided = false, accepted = false;
    size_t order = 0;    // arrival order, for equal stamps
  };

  double t_of(uint64_t seq) const { return static_cast<double>(seq) / cfg_.rep_rate_hz; }
  // Interval [t_s, t_s+1) after the measurements at t_s: kick, the measurements inside it in
  // time order (propagating to each stamp), propagation to t_s+1.
  void run_interval(const Slot& s, X& x, Cov7& P);
  // The measurements of `slot` stamped at its instant (at_start) or inside its interval.
  void apply_measurements_at(uint64_t slot, bool at_start, double t_lo, X& x, Cov7& P);
  void propagate(X& x, Cov7& P, double dt_s);
  void kick(X& x, Cov7& P, const Vec3& dL_N);
  bool update(const RotationMeasurement& m, Stored& st, X& x, Cov7& P);
  bool reset_to(const RotationMeasurement& m, X& x);
  template <int M>
  bool ekf_update(const Eigen::Matrix<double, M, 1>& r, const Eigen::Matrix<double, M, 7>& H,
                  const Eigen::Matrix<double, M, M>& R, Stored& st, X& x, Cov7& P,
                  const Cov7* gain_projection);
  void replay_from(uint64_t seq);
  void trim();

  EstimatorConfig cfg_;
  physics::RigidBody body_;
  std::deque<Slot> hist_;      // hist_.back() is the current pulse (not yet stepped)
  std::deque<Stored> meas_;    // sorted by (t, order)
  X x_;                        // current estimate: hist_.back() + measurements at its time
  Cov7 P_;
  double gate_[8] = {};  // chi-square thresholds for 1..7 dof
  size_t arrivals_ = 0;
  EstimatorCounters counters_;
};

}  // namespace despin::mission
