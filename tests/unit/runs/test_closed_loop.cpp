// The in-process closed loop on DMSP (docs/resync.md, deploy/scenarios/dmsp-closed-loop.pbtxt): a
// truth world whose material couples 0.7 × the model's momentum and whose initial spin is
// 20 % faster than the twin believes. The twin's filter must find both from measurements.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "mission/runs/inproc_run.hpp"

using namespace despin;

namespace {

const std::string kScenario = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-closed-loop.pbtxt";
const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

struct LoopRun {
  scenario::LoadedScenario scn;
  std::unique_ptr<mission::TargetModel> model;
  mission::RunResult result;
};

LoopRun run(const std::string& path, const std::vector<scenario::Override>& ov) {
  LoopRun r{scenario::load_scenario(path, ov), nullptr, {}};
  r.model = std::make_unique<mission::TargetModel>(r.scn);
  r.result = mission::run_inproc(r.scn, *r.model, mission::stop_rule(r.scn), r.scn.proto.run().seed());
  return r;
}
LoopRun run(const std::vector<scenario::Override>& ov) { return run(kScenario, ov); }

const std::vector<scenario::Override> kNoSensors = {{"resync.rate.rate_hz", "0"},
                                                    {"resync.attitude.rate_hz", "0"}};

}  // namespace

// The acceptance figure: after 30 s (1500 pulses, ≈ 4 true revolutions) the twin's
// rate error is below 1 % and k̂ within 5 % of 0.7, and stays so to the end (40 s).
TEST(ClosedLoop, LearnsRateAndCouplingScaleOnDmsp) {
  const LoopRun r = run({});
  ASSERT_EQ(r.result.resync.size(), 2000u);
  for (const auto& x : r.result.resync) {
    if (x.t_s < 30.0) continue;
    ASSERT_LT(x.rate_error_rel, 0.01) << "t = " << x.t_s;
    ASSERT_NEAR(x.coupling_scale, 0.7, 0.05 * 0.7) << "t = " << x.t_s;
  }
  const auto& last = r.result.resync.back();
  std::printf("closed loop t=%.2f s: rate error %.3e, attitude error %.3e rad, k = %.4f ± %.4f\n",
              last.t_s, last.rate_error_rel, last.attitude_error_rad, last.coupling_scale,
              last.coupling_scale_sigma);
  EXPECT_LT(std::abs(last.coupling_scale - 0.7), 4.0 * last.coupling_scale_sigma);  // consistent
  EXPECT_EQ(r.result.resync_stats.estimator.rejected, 0u);
  EXPECT_EQ(r.result.resync_stats.estimator.accepted, r.result.resync_stats.plant.delivered);
}

// The same run without measurements keeps the error: the filter does the work.
TEST(ClosedLoop, WithoutMeasurementsTheErrorStays) {
  auto ov = kNoSensors;
  ov.push_back({"run.duration_s", "10"});
  const LoopRun r = run(ov);
  const auto& last = r.result.resync.back();
  EXPECT_GT(last.rate_error_rel, 0.16);  // (1.2 − 1) / 1.2 = 0.167 of the true rate
  EXPECT_EQ(last.coupling_scale, 1.0);
  EXPECT_EQ(r.result.resync_stats.plant.delivered, 0u);
}

// Gross rate outliers (1000 σ, 5 % of the samples) are rejected by the gate and counted;
// the estimate still converges.
TEST(ClosedLoop, OutliersAreRejectedAndCounted) {
  const LoopRun r = run({{"resync.rate.outlier_probability", "0.05"},
                         {"resync.rate.outlier_sigma_multiple", "1000"}});
  const auto& s = r.result.resync_stats;
  std::printf("outliers injected %llu, rejected %llu of %llu delivered\n",
              static_cast<unsigned long long>(s.plant.outliers_injected),
              static_cast<unsigned long long>(s.estimator.rejected),
              static_cast<unsigned long long>(s.plant.delivered));
  EXPECT_GT(s.plant.outliers_injected, 5u);
  // Every outlier is rejected; a good sample fails a 0.9999 gate with probability 1e-4.
  EXPECT_GE(s.estimator.rejected, s.plant.outliers_injected);
  EXPECT_LE(s.estimator.rejected, s.plant.outliers_injected + 1);
  EXPECT_LT(r.result.resync.back().rate_error_rel, 0.01);
  EXPECT_NEAR(r.result.resync.back().coupling_scale, 0.7, 0.05 * 0.7);
}

// Measurements 0.3 s late (15 pulses) are applied at their time stamps: the loop converges as
// on time (the exact on-time/late equality is in TwinEstimator.LateMeasurements...).
TEST(ClosedLoop, LateMeasurementsStillConverge) {
  const LoopRun r = run({{"resync.rate.latency_s", "0.3"}, {"resync.attitude.latency_s", "0.3"}});
  const auto& s = r.result.resync_stats;
  EXPECT_EQ(s.estimator.late, s.plant.delivered);  // every one arrived after its pulse
  EXPECT_EQ(s.estimator.rejected, 0u);
  EXPECT_LT(r.result.resync.back().rate_error_rel, 0.01);
  EXPECT_NEAR(r.result.resync.back().coupling_scale, 0.7, 0.05 * 0.7);
}

// A ground light curve (spin period only, 1 Hz, 1 ms on 6.3 s, 0.5 s late) converges the spin rate.
TEST(ClosedLoop, SpinPeriodOnlyConvergesTheSpinRate) {
  auto ov = kNoSensors;
  ov.insert(ov.end(), {{"resync.spin_period.rate_hz", "1"}, {"resync.spin_period.sigma_s", "1e-3"},
                       {"resync.spin_period.latency_s", "0.5"}, {"run.duration_s", "20"}});
  const LoopRun r = run(ov);
  const auto& last = r.result.resync.back();
  const double spin_error = std::abs(last.omega_twin_B_rad_s.norm() - last.omega_true_B_rad_s.norm()) /
                            last.omega_true_B_rad_s.norm();
  std::printf("spin-period only: |ω| error %.3e after %.1f s\n", spin_error, last.t_s);
  EXPECT_LT(spin_error, 0.01);
  EXPECT_LT(last.rate_error_rel, 0.01);  // flat spin: the rate is the spin rate
  EXPECT_GT(r.result.resync.front().rate_error_rel, 0.16);
}

// Reset-to-measurement: the twin takes each measurement; k is not learned.
TEST(ClosedLoop, ResetPolicyFollowsTheMeasurements) {
  const LoopRun r = run({{"resync.policy", "RESYNC_RESET"}, {"run.duration_s", "4"}});
  for (const auto& x : r.result.resync) {
    if (x.measurements > 0) {
      EXPECT_LT(x.rate_error_rel, 1e-6);  // σ = 1e-7 rad/s on 0.99
    }
    EXPECT_EQ(x.coupling_scale, 1.0);
  }
}

// Policy none runs the open loop, bit for bit the scenario without a resync block.
TEST(ClosedLoop, PolicyNoneIsTheOpenLoopBitForBit) {
  const std::vector<scenario::Override> light = {{"optimiser.map_resolution", "32"}, {"optimiser.candidates", "2"},
                                                 {"laser.rays_per_pulse", "2000"}, {"run.duration_s", "1"}};
  auto ov = light;
  ov.push_back({"resync.policy", "RESYNC_NONE"});
  const LoopRun a = run(ov);
  const LoopRun b = run(kDmsp, light);
  ASSERT_EQ(a.result.records.size(), b.result.records.size());
  EXPECT_TRUE(a.result.resync.empty());
  for (size_t i = 0; i < a.result.records.size(); ++i) {
    ASSERT_EQ(a.result.records[i].omega_BN_B_rad_s, b.result.records[i].omega_BN_B_rad_s);
    ASSERT_EQ(a.result.records[i].delta_L_N_kgm2_s, b.result.records[i].delta_L_N_kgm2_s);
  }
  // A scenario without the block resolves without it (its hash is unchanged by the resync block's existence).
  EXPECT_EQ(scenario::resolved_text(b.scn).find("resync"), std::string::npos);
}

TEST(ClosedLoop, ResyncBlockIsValidated) {
  try {
    scenario::load_scenario(kScenario, {{"resync.rate.sigma_rad_s", "0"}, {"resync.ekf.gate_probability", "1"},
                                        {"resync.plant.coupling_scale", "-1"}});
    FAIL() << "expected a ScenarioError";
  } catch (const scenario::ScenarioError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("resync.rate.sigma_rad_s = 0 rad/s: must be > 0 when the sensor is on"), std::string::npos) << w;
    EXPECT_NE(w.find("resync.ekf.gate_probability = 1"), std::string::npos) << w;
    EXPECT_NE(w.find("resync.plant.coupling_scale = -1"), std::string::npos) << w;
  }
}
