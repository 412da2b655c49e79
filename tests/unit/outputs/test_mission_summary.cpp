// Mission figures: the paper's §5.2 / §5.4 arithmetic, reproduced from synthetic pulse rows.
#include <gtest/gtest.h>

#include <cmath>

#include "mission/outputs/mission_summary.hpp"

using despin::Vec3;
using namespace despin::mission;

namespace {

// One DMSP revolution at 50 Hz (380 pulses) with a constant ΔL_z per pulse chosen so the
// revolution removes 0.311 g m²/s and puts 131.5 J on target (paper §5.2, §5.4).
std::vector<PulseRecord> paper_revolution(SummaryInputs& in) {
  const double Iz = 460.0, period = 7.6;
  in.initial_omega_BN_B_rad_s = Vec3(0, 0, 2 * M_PI / period);
  in.initial_L_N_kgm2_s = Vec3(0, 0, Iz * 2 * M_PI / period);
  in.final_omega_BN_B_rad_s = in.initial_omega_BN_B_rad_s;
  in.rep_rate_hz = 50.0;
  in.efficiency_total = 0.2;
  in.capture_rate_rad_s = 4.0 * M_PI / 180.0;
  std::vector<PulseRecord> rows(380);
  for (size_t k = 0; k < rows.size(); ++k) {
    rows[k].seq = k;
    rows[k].t_s = k / 50.0;
    rows[k].omega_BN_B_rad_s = in.initial_omega_BN_B_rad_s;
    rows[k].delta_L_N_kgm2_s = Vec3(0, 0, -0.311e-3 / 380.0);
    rows[k].energy_fired_J = 0.42;
    rows[k].energy_on_target_J = 131.5 / 380.0;
    rows[k].energy_missed_J = 0.42 - 131.5 / 380.0;
  }
  return rows;
}

}  // namespace

TEST(MissionSummary, ReproducesThePapersDespinTimeAndPower) {
  SummaryInputs in;
  const auto rows = paper_revolution(in);
  const MissionSummary s = summarise(rows, in);
  EXPECT_EQ(s.pulses_fired, 380u);
  EXPECT_NEAR(s.sim_time_s, 7.6, 1e-12);
  EXPECT_NEAR(s.revolutions, 1.0, 1e-12);
  EXPECT_NEAR(s.initial_L_kgm2_s, 380.29, 0.01);           // paper: 380.3
  EXPECT_NEAR(s.capture_L_kgm2_s, 32.11, 0.01);            // paper: 32 at 4°/s
  EXPECT_NEAR(s.delta_L_z_per_rev_kgm2_s, -0.311e-3, 1e-12);
  EXPECT_NEAR(s.transverse_delta_L_per_rev_kgm2_s, 0.0, 1e-15);
  // (380.3 − 32.1) / 0.311e-3 revolutions × 7.6 s = 98.5 days (paper §5.2).
  EXPECT_NEAR(s.despin_time_estimate_days, 98.5, 0.1);
  // P = 131.5 J / (0.2 × 7.6 s) = 86.5 W (paper Eq. 14).
  EXPECT_NEAR(s.mean_power_W, 86.5, 0.05);
  EXPECT_NEAR(s.mean_power_fired_W, 0.42 * 50 / 0.2, 1e-9);
}

TEST(MissionSummary, DoublingTheRepetitionRateHalvesTheEstimate) {
  SummaryInputs in;
  auto rows = paper_revolution(in);
  const double d50 = summarise(rows, in).despin_time_estimate_days;
  // Same ΔL per pulse, twice the pulses per revolution.
  in.rep_rate_hz = 100.0;
  auto rows100 = rows;
  rows100.insert(rows100.end(), rows.begin(), rows.end());
  const double d100 = summarise(rows100, in).despin_time_estimate_days;
  EXPECT_NEAR(d100 / d50, 0.5, 1e-12);
}

TEST(MissionSummary, NoEstimateWhenTheSpinGrows) {
  SummaryInputs in;
  auto rows = paper_revolution(in);
  for (auto& r : rows) r.delta_L_N_kgm2_s = -r.delta_L_N_kgm2_s;
  const MissionSummary s = summarise(rows, in);
  EXPECT_LT(s.despin_time_estimate_days, 0.0);
  EXPECT_TRUE(to_json(s)["despin_time_estimate_days"].is_null());
}

TEST(MissionSummary, HeldPulsesAreCountedApartAndTransverseRateMeasured) {
  SummaryInputs in;
  auto rows = paper_revolution(in);
  rows[3].held = true;
  rows[7].omega_BN_B_rad_s = Vec3(0.003, 0.004, 0.8);  // 0.005 rad/s off the spin axis
  const MissionSummary s = summarise(rows, in);
  EXPECT_EQ(s.pulses_held, 1u);
  EXPECT_EQ(s.pulses_fired, 379u);
  EXPECT_NEAR(s.max_transverse_rate_deg_s, 0.005 * 180 / M_PI, 1e-12);
}
