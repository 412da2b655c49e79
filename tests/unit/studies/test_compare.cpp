// `despin compare` on two small targets: the table's figures agree with each other.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "mission/studies/compare.hpp"

using namespace despin;

TEST(Compare, TwoSmallTargetsGiveConsistentFigures) {
  const std::string dir = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/";
  mission::CompareConfig cfg;
  cfg.scenario_paths = {dir + "cubesat-3u.pbtxt", dir + "dmsp-5d2-f11.pbtxt"};
  cfg.overrides = {{"optimiser.map_resolution", "32"}, {"optimiser.candidates", "2"},
                   {"laser.rays_per_pulse", "2000"}};
  cfg.revolutions = 0.05;  // 25 pulses of the CubeSat (10 s), 19 of DMSP (7.6 s)
  const auto rows = mission::run_compare(cfg);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].target, "cubesat-3u");
  EXPECT_EQ(rows[1].target, "dmsp-5d2-f11");
  EXPECT_EQ(rows[0].pulses, 25u);
  EXPECT_EQ(rows[1].pulses, 19u);
  for (const auto& r : rows) {
    SCOPED_TRACE(r.target);
    const auto& s = r.summary;
    EXPECT_EQ(s.pulses_fired + s.pulses_held, r.pulses);
    // energy fired = pulses fired × pulse energy
    EXPECT_NEAR(s.energy_fired_J, s.pulses_fired * r.pulse_energy_J, 1e-9 * s.energy_fired_J);
    EXPECT_NEAR(s.revolutions, 0.05, 0.05 / r.pulses);
    ASSERT_LT(s.delta_L_z_per_rev_kgm2_s, 0.0) << "the spin must decrease";
    // de-spin estimate = (L0 − L_capture) / (−ΔL_z per rev / spin period)
    const double T = s.spin_period_s;
    const double days = (s.initial_L_kgm2_s - s.capture_L_kgm2_s) /
                        (-s.delta_L_z_per_rev_kgm2_s / T) / 86400.0;
    EXPECT_NEAR(s.despin_time_estimate_days, days, 1e-9 * days);
    // energy to capture = fired power × de-spin time
    EXPECT_NEAR(r.energy_to_capture_J,
                s.pulses_fired * r.pulse_energy_J / (r.pulses / r.rep_rate_hz) * days * 86400.0,
                1e-9 * r.energy_to_capture_J);
    // capture L = L0 · capture rate / |ω0| (4 °/s for both)
    EXPECT_NEAR(s.capture_L_kgm2_s,
                s.initial_L_kgm2_s * (4.0 * M_PI / 180.0) / (2.0 * M_PI / s.spin_period_s),
                1e-9 * s.capture_L_kgm2_s);
  }
  const std::string out = testing::TempDir() + "/despin_compare_test";
  std::filesystem::remove_all(out);
  mission::write_compare_outputs(rows, out);
  std::ifstream csv(out + "/compare.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header, mission::kCompareCsvHeader);
  int n = 0;
  while (std::getline(csv, line)) ++n;
  EXPECT_EQ(n, 2);
  for (const char* f : {"compare.md", "compare_despin_days.png", "compare_delta_L.png"})
    EXPECT_GT(std::filesystem::file_size(out + "/" + f), 100u) << f;
}
