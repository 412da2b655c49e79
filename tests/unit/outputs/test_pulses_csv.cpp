// pulses.csv: every double printed with 17 significant digits reads back bit for bit.
#include <gtest/gtest.h>

#include <cmath>

#include "mission/outputs/mission_outputs.hpp"

using despin::Vec3;
using namespace despin::mission;

TEST(PulsesCsv, RoundTripsEveryDoubleExactly) {
  std::vector<PulseRecord> rows(3);
  for (int i = 0; i < 3; ++i) {
    rows[i].seq = i;
    rows[i].t_s = i / 50.0;
    rows[i].omega_BN_B_rad_s = Vec3(1.0 / 3.0, M_PI * i, -1e-300);
    rows[i].delta_L_N_kgm2_s = Vec3(std::nextafter(1e-7, 1.0), 0, -2.5e-9);
    rows[i].hits = 1000 + i;
    rows[i].held = i == 1;
    rows[i].aim_dir_N = Vec3(1, 0, 0).normalized();
  }
  const std::string path = ::testing::TempDir() + "/pulses_roundtrip.csv";
  write_pulses_csv(rows, path);
  const auto back = read_pulses_csv(path);
  ASSERT_EQ(back.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(back[i].seq, rows[i].seq);
    EXPECT_EQ(back[i].t_s, rows[i].t_s);
    EXPECT_EQ(back[i].omega_BN_B_rad_s, rows[i].omega_BN_B_rad_s);
    EXPECT_EQ(back[i].delta_L_N_kgm2_s, rows[i].delta_L_N_kgm2_s);
    EXPECT_EQ(back[i].held, rows[i].held);
    EXPECT_EQ(back[i].hits, rows[i].hits);
  }
}
