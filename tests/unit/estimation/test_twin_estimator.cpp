// The twin estimator (docs/resync.md) against a synthetic truth: a TwinCore that receives k_true ×
// the predicted angular impulse of every pulse, measured by seeded Gaussian sensors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <Eigen/Eigenvalues>

#include "mission/estimation/twin_estimator.hpp"

using namespace despin;
using mission::MeasurementOutcome;
using mission::RotationMeasurement;

namespace {

constexpr double kRep = 50.0;

Mat3 dmsp_inertia() { return Vec3(1500.0, 1700.0, 460.0).asDiagonal(); }  // paper §5 [kg m²]

physics::RigidBodyState truth_initial() {
  physics::RigidBodyState s;
  s.q_BN = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
  s.omega_BN_B = Vec3(0.002, -0.001, 2.0 * M_PI / 7.6);
  return s;
}

// Predicted angular impulse of pulse j [kg m²/s]: a decelerating torque with wobbling
// transverse parts (larger than DMSP's so the test converges in seconds).
Vec3 predicted_dL(uint64_t j) {
  const double a = static_cast<double>(j);
  return Vec3(3e-3 * std::sin(0.3 * a), 3e-3 * std::cos(0.2 * a), -2e-3);
}

mission::EstimatorConfig config(double rate_error_fraction) {
  mission::EstimatorConfig c;
  c.inertia_B_kgm2 = dmsp_inertia();
  c.initial = truth_initial();
  c.initial.omega_BN_B *= 1.0 / (1.0 + rate_error_fraction);  // the truth spins (1 + e) × faster
  c.rep_rate_hz = kRep;
  c.sigma_omega_rad_s = 0.3;
  return c;
}

// Measurements of the truth every `every` pulses (ω at sigma_w, attitude at sigma_q).
struct Truth {
  std::vector<mission::TwinState> states;  // before pulse j
};

Truth simulate(uint64_t pulses, double k_true) {
  mission::TwinConfig tc;
  tc.inertia_B_kgm2 = dmsp_inertia();
  tc.initial = truth_initial();
  tc.rep_rate_hz = kRep;
  mission::TwinCore core(tc);
  Truth t;
  for (uint64_t j = 0; j <= pulses; ++j) {
    t.states.push_back(core.state());
    core.step(k_true * predicted_dL(j));
  }
  return t;
}

std::vector<RotationMeasurement> measure(const Truth& t, uint64_t every, double sigma_w, double sigma_q,
                                         uint64_t seed = 7) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<RotationMeasurement> out;
  for (size_t j = 0; j < t.states.size(); j += every) {
    RotationMeasurement m;
    m.seq = out.size();
    m.t_s = t.states[j].t_s;
    if (sigma_w > 0.0) {
      m.has_omega = true;
      m.omega_BN_B_rad_s = t.states[j].omega_BN_B_rad_s + sigma_w * Vec3(g(rng), g(rng), g(rng));
      m.omega_cov_rad2_s2 = Mat3::Identity() * sigma_w * sigma_w;
    }
    if (sigma_q > 0.0) {
      m.has_attitude = true;
      const Vec3 e = sigma_q * Vec3(g(rng), g(rng), g(rng));
      m.q_BN = t.states[j].q_BN * Quat(Eigen::AngleAxisd(e.norm(), e.normalized()));
      m.attitude_cov_rad2 = Mat3::Identity() * sigma_q * sigma_q;
    }
    out.push_back(m);
  }
  return out;
}

// Runs the estimator over `pulses`; measurement i is delivered at the first pulse instant at
// or after its stamp + delay (restamp: pretend it was taken at arrival, the naive handling).
mission::TwinEstimator run(const mission::EstimatorConfig& c, uint64_t pulses,
                           const std::vector<RotationMeasurement>& ms, double delay_s,
                           bool restamp = false, std::vector<MeasurementOutcome>* outcomes = nullptr) {
  mission::TwinEstimator est(c);
  size_t next = 0;
  for (uint64_t j = 0; j <= pulses; ++j) {
    const double t = static_cast<double>(j) / kRep;
    std::vector<RotationMeasurement> due;
    while (next < ms.size() && ms[next].t_s + delay_s <= t + 1e-9) {
      due.push_back(ms[next++]);
      if (restamp) due.back().t_s = t;
    }
    if (!due.empty()) {
      const auto o = est.add(due);
      if (outcomes) outcomes->insert(outcomes->end(), o.begin(), o.end());
    }
    if (j < pulses) est.step(predicted_dL(j));
  }
  return est;
}

double rate_error(const mission::TwinEstimator& e, const Truth& t) {
  const auto& truth = t.states.at(e.estimate().seq);
  return (e.estimate().omega_BN_B_rad_s - truth.omega_BN_B_rad_s).norm() / truth.omega_BN_B_rad_s.norm();
}

}  // namespace

TEST(ChiSquare, QuantilesMatchTablesAndClosedForms) {
  EXPECT_NEAR(mission::chi_square_quantile(0.95, 1), 3.841458820694124, 1e-9);   // 1.959964²
  EXPECT_NEAR(mission::chi_square_quantile(0.99, 2), -2.0 * std::log(0.01), 1e-9);  // dof 2: −2 ln(1−p)
  EXPECT_NEAR(mission::chi_square_quantile(0.9999, 3), 21.107513, 1e-5);          // table value
  EXPECT_NEAR(mission::chi_square_quantile(0.5, 6), 5.348121, 1e-5);              // median, dof 6
  EXPECT_THROW(mission::chi_square_quantile(1.0, 3), std::invalid_argument);
}

// With k̂ = 1 and no measurements the estimator's mean is the twin's own prediction.
TEST(TwinEstimator, WithoutMeasurementsIsTheTwinBitForBit) {
  mission::EstimatorConfig c = config(0.0);
  mission::TwinEstimator est(c);
  mission::TwinConfig tc;
  tc.inertia_B_kgm2 = c.inertia_B_kgm2;
  tc.initial = c.initial;
  tc.rep_rate_hz = kRep;
  mission::TwinCore twin(tc);
  for (uint64_t j = 0; j < 300; ++j) {
    est.step(predicted_dL(j));
    twin.step(predicted_dL(j));
  }
  const auto a = est.twin_state(), b = twin.state();
  EXPECT_EQ(a.seq, b.seq);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a.omega_BN_B_rad_s[i], b.omega_BN_B_rad_s[i]);
  EXPECT_EQ(a.q_BN.coeffs(), b.q_BN.coeffs());
  // The covariance grows but stays symmetric positive definite.
  const Eigen::SelfAdjointEigenSolver<mission::Cov7> es(est.estimate().P);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}

TEST(TwinEstimator, LearnsRateAndCouplingScale) {
  const uint64_t pulses = 500;  // 10 s
  const Truth truth = simulate(pulses, 0.7);
  const auto ms = measure(truth, 5, 1e-6, 1e-3);
  const auto est = run(config(0.2), pulses, ms, 0.0);
  const auto e = est.estimate();
  EXPECT_LT(rate_error(est, truth), 1e-4);
  const double sk = std::sqrt(e.P(6, 6));
  EXPECT_NEAR(e.coupling_scale, 0.7, 0.02);
  EXPECT_LT(std::abs(e.coupling_scale - 0.7), 4.0 * sk);  // consistent with its own covariance
  EXPECT_EQ(est.counters().accepted, ms.size());
  EXPECT_EQ(est.counters().rejected, 0u);
  // Without measurements the initial error stays: the truth is 20 % faster.
  const auto open = run(config(0.2), pulses, {}, 0.0);
  EXPECT_GT(rate_error(open, truth), 0.15);
  EXPECT_EQ(open.estimate().coupling_scale, 1.0);
}

// Measurements stamped in the past are applied at their stamps: 0.3 s (15 pulses) late gives
// the on-time estimate to round-off; treating them as current does not.
TEST(TwinEstimator, LateMeasurementsAreAppliedAtTheirTimeStamps) {
  const uint64_t pulses = 400;
  const Truth truth = simulate(pulses, 0.7);
  const auto ms = measure(truth, 5, 1e-6, 1e-3);
  const auto on_time = run(config(0.2), pulses, ms, 0.0);
  const auto late = run(config(0.2), pulses, ms, 0.3);
  const auto naive = run(config(0.2), pulses, ms, 0.3, true);
  // The late run has not yet received the last 0.3 s of measurements: compare both at the
  // state their shared measurements fix, i.e. rerun the on-time filter without those.
  std::vector<RotationMeasurement> shared;
  for (const auto& m : ms)
    if (m.t_s + 0.3 <= pulses / kRep + 1e-9) shared.push_back(m);
  const auto on_time_shared = run(config(0.2), pulses, shared, 0.0);
  const auto a = on_time_shared.estimate(), b = late.estimate();
  EXPECT_GT(late.counters().late, 0u);
  EXPECT_NEAR(a.coupling_scale, b.coupling_scale, 1e-9);
  EXPECT_LT((a.omega_BN_B_rad_s - b.omega_BN_B_rad_s).norm(), 1e-12);
  EXPECT_LT(a.q_BN.angularDistance(b.q_BN), 1e-9);
  // Naive handling is off by far more than the measurement noise (1e-6 rad/s).
  EXPECT_GT(rate_error(naive, truth) * truth.states.back().omega_BN_B_rad_s.norm(), 1e-5);
  EXPECT_LT(rate_error(late, truth), 1e-4);
  EXPECT_LT(rate_error(on_time, truth), 1e-4);
}

TEST(TwinEstimator, OutliersAreRejectedAndCounted) {
  const uint64_t pulses = 400;
  const Truth truth = simulate(pulses, 0.7);
  const auto ms = measure(truth, 5, 1e-6, 1e-3);
  auto with_outliers = ms;
  for (size_t i : {20u, 45u, 60u}) {  // 0.4 mrad/s = 400σ on one axis
    with_outliers[i].omega_BN_B_rad_s.x() += 4e-4;
  }
  std::vector<MeasurementOutcome> outcomes;
  const auto est = run(config(0.2), pulses, with_outliers, 0.0, false, &outcomes);
  EXPECT_EQ(est.counters().rejected, 3u);
  EXPECT_EQ(est.counters().accepted, ms.size() - 3);
  EXPECT_EQ(outcomes.at(20), MeasurementOutcome::kRejected);
  EXPECT_EQ(outcomes.at(45), MeasurementOutcome::kRejected);
  EXPECT_EQ(outcomes.at(21), MeasurementOutcome::kAccepted);
  // A rejected measurement leaves no trace: same estimate as without the three samples.
  auto without = ms;
  without.erase(without.begin() + 60);
  without.erase(without.begin() + 45);
  without.erase(without.begin() + 20);
  const auto clean = run(config(0.2), pulses, without, 0.0);
  EXPECT_EQ(clean.estimate().coupling_scale, est.estimate().coupling_scale);
  EXPECT_EQ(clean.estimate().omega_BN_B_rad_s, est.estimate().omega_BN_B_rad_s);
}

TEST(TwinEstimator, TooOldAndFutureMeasurements) {
  mission::EstimatorConfig c = config(0.0);
  c.history_s = 1.0;
  mission::TwinEstimator est(c);
  for (uint64_t j = 0; j < 100; ++j) est.step(predicted_dL(j));  // t = 2 s
  RotationMeasurement m;
  m.has_omega = true;
  m.omega_BN_B_rad_s = est.estimate().omega_BN_B_rad_s;
  m.omega_cov_rad2_s2 = Mat3::Identity() * 1e-12;
  m.t_s = 0.5;  // 1.5 s old, history 1 s
  EXPECT_EQ(est.add(m), MeasurementOutcome::kTooOld);
  m.t_s = 2.5;
  EXPECT_EQ(est.add(m), MeasurementOutcome::kPending);
  EXPECT_EQ(est.counters().too_old, 1u);
}

// A light-curve spin period (|ω| only) still converges the spin rate.
TEST(TwinEstimator, SpinPeriodOnlyConvergesTheSpinRate) {
  const uint64_t pulses = 500;
  const Truth truth = simulate(pulses, 1.0);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<RotationMeasurement> ms;
  const double sigma_T = 1e-4;  // [s] on 6.3 s
  for (size_t j = 0; j < truth.states.size(); j += 50) {
    RotationMeasurement m;
    m.t_s = truth.states[j].t_s;
    m.has_period = true;
    m.spin_period_s = 2.0 * M_PI / truth.states[j].omega_BN_B_rad_s.norm() + sigma_T * g(rng);
    m.period_sigma_s = sigma_T;
    ms.push_back(m);
  }
  const auto est = run(config(0.2), pulses, ms, 0.0);
  const double w_true = truth.states.back().omega_BN_B_rad_s.norm();
  const double w_est = est.estimate().omega_BN_B_rad_s.norm();
  EXPECT_LT(std::abs(w_est - w_true) / w_true, 1e-4);  // σ_ω/ω = σ_T/T = 1.6e-5
  // The spin-axis rate follows, and the transverse rates (unobservable from |ω|) are not
  // dragged by it: the vector error is the initial transverse error, 0.2/1.2 of 2 mrad/s.
  EXPECT_LT(rate_error(est, truth), 1e-3);
  EXPECT_LT(std::abs(est.estimate().omega_BN_B_rad_s.z() - truth.states.back().omega_BN_B_rad_s.z()) / w_true, 1e-3);
  const auto open = run(config(0.2), pulses, {}, 0.0);
  EXPECT_GT(std::abs(open.estimate().omega_BN_B_rad_s.norm() - w_true) / w_true, 0.15);
}

TEST(TwinEstimator, ResetPolicyTakesTheMeasurement) {
  mission::EstimatorConfig c = config(0.2);
  c.policy = mission::ResyncPolicy::kReset;
  mission::TwinEstimator est(c);
  for (uint64_t j = 0; j < 10; ++j) est.step(predicted_dL(j));
  RotationMeasurement m;
  m.t_s = 10 / kRep;
  m.has_omega = true;
  m.omega_BN_B_rad_s = Vec3(0.01, 0.02, 0.9);
  m.omega_cov_rad2_s2 = Mat3::Identity() * 1e-6;
  EXPECT_EQ(est.add(m), MeasurementOutcome::kAccepted);
  EXPECT_EQ(est.estimate().omega_BN_B_rad_s, m.omega_BN_B_rad_s);
  EXPECT_EQ(est.estimate().coupling_scale, 1.0);
  // None ignores measurements.
  c.policy = mission::ResyncPolicy::kNone;
  mission::TwinEstimator none(c);
  EXPECT_EQ(none.add(m), MeasurementOutcome::kIgnored);
}

// A measurement stamped between two pulses is applied at its stamp: the interval is split
// there (kick, propagate to the stamp, update, propagate on). Taking it at the pulse instant
// instead is wrong by the rotation of the transverse rates over the gap.
TEST(TwinEstimator, MidIntervalStampsAreAppliedAtTheirTime) {
  const uint64_t pulses = 400;
  const Truth truth = simulate(pulses, 0.7);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  physics::RigidBody body(physics::RigidBodyConfig{dmsp_inertia(), 0.01});
  std::vector<RotationMeasurement> mid, at_pulse;
  const double sigma = 1e-6;
  for (size_t j = 0; j < pulses; j += 5) {
    // Truth 0.6 of an interval after pulse j's kick.
    body.reset({truth.states[j].q_BN, truth.states[j].omega_BN_B_rad_s});
    body.apply_delta_L_N(0.7 * predicted_dL(j));
    body.propagate(0.6 / kRep);
    RotationMeasurement m;
    m.t_s = (j + 0.6) / kRep;
    m.has_omega = true;
    m.omega_BN_B_rad_s = body.state().omega_BN_B + sigma * Vec3(g(rng), g(rng), g(rng));
    m.omega_cov_rad2_s2 = Mat3::Identity() * sigma * sigma;
    mid.push_back(m);
    m.t_s = static_cast<double>(j) / kRep;  // the same sample, stamped at the pulse instant
    at_pulse.push_back(m);
  }
  const auto right = run(config(0.2), pulses, mid, 0.0);
  const auto wrong = run(config(0.2), pulses, at_pulse, 0.0);
  EXPECT_EQ(right.counters().rejected, 0u);
  EXPECT_LT(rate_error(right, truth), 1e-5);
  EXPECT_NEAR(right.estimate().coupling_scale, 0.7, 0.03);
  // Mis-stamped by 0.012 s the samples disagree with the dynamics: gated out or biased.
  EXPECT_TRUE(wrong.counters().rejected > 0 || rate_error(wrong, truth) > 10 * rate_error(right, truth))
      << "right " << rate_error(right, truth) << " wrong " << rate_error(wrong, truth) << " rejected " << wrong.counters().rejected;
  std::printf("mid-interval: right %.3e, mis-stamped %.3e (%llu rejected)\n", rate_error(right, truth), rate_error(wrong, truth), static_cast<unsigned long long>(wrong.counters().rejected));
}
