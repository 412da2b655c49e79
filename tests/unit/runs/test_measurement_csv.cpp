// The measurement file (a light curve, real rate measurements) feeding the twin (docs/resync.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "mission/runs/inproc_run.hpp"
#include "mission/estimation/measurement_csv.hpp"

using namespace despin;

namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("despin_resync_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& text) {
  try {
    mission::read_measurement_csv(write_temp("bad.csv", text));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(MeasurementCsv, ReadsGroupsAndSortsByArrival) {
  const std::string path = write_temp("ok.csv",
                                      "# light curve and a rate sample\n"
                                      "t_s,arrival_s,spin_period_s,period_sigma_s,omega_x_rad_s,omega_y_rad_s,omega_z_rad_s,omega_sigma_rad_s\n"
                                      "2.0,2.5,6.3,0.01,,,,\n"
                                      "1.0,3.0,,,0.1,0.2,0.3,1e-4\n");
  const auto ms = mission::read_measurement_csv(path);
  ASSERT_EQ(ms.size(), 2u);
  EXPECT_EQ(ms[0].arrival_s, 2.5);
  EXPECT_TRUE(ms[0].m.has_period);
  EXPECT_FALSE(ms[0].m.has_omega);
  EXPECT_EQ(ms[0].m.spin_period_s, 6.3);
  EXPECT_EQ(ms[1].m.t_s, 1.0);
  EXPECT_TRUE(ms[1].m.has_omega);
  EXPECT_EQ(ms[1].m.omega_BN_B_rad_s, Vec3(0.1, 0.2, 0.3));
  EXPECT_DOUBLE_EQ(ms[1].m.omega_cov_rad2_s2(2, 2), 1e-8);
}

TEST(MeasurementCsv, ErrorsNameFileLineAndCell) {
  EXPECT_NE(error_of("t_s,spin_period_s,period_sigma_s\n1,abc,0.1\n").find("bad.csv:2: spin_period_s = 'abc': not a finite number"),
            std::string::npos);
  EXPECT_NE(error_of("t_s,speed\n").find("bad.csv:1: unknown column 'speed'"), std::string::npos);
  EXPECT_NE(error_of("t_s,spin_period_s,period_sigma_s\n1,6.3,\n").find("bad.csv:2: incomplete group"), std::string::npos);
  EXPECT_NE(error_of("t_s,arrival_s,spin_period_s,period_sigma_s\n2,1,6.3,0.1\n").find("arrival_s is before t_s"),
            std::string::npos);
  EXPECT_NE(error_of("t_s,spin_period_s,period_sigma_s\n2,,\n").find("no measured group"), std::string::npos);
}

// A light curve file (one period a second, 1 ms, arriving 1 s late) converges the closed
// loop's spin rate with every sensor off.
TEST(MeasurementCsv, LightCurveFileConvergesTheSpinRate) {
  const std::string scn_path = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-closed-loop.pbtxt";
  std::vector<scenario::Override> ov = {{"resync.rate.rate_hz", "0"}, {"resync.attitude.rate_hz", "0"},
                                        {"run.duration_s", "15"}};
  // The truth's spin period: the plant starts 20 % faster and de-spins by ~1e-6 rad/s in 15 s.
  auto scn = scenario::load_scenario(scn_path, ov);
  const double w0 = 1.2 * scn.initial_state.omega_BN_B.norm();
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::string csv = "t_s,arrival_s,spin_period_s,period_sigma_s\n";
  for (int i = 0; i < 15; ++i) {
    char row[128];
    std::snprintf(row, sizeof row, "%d,%d,%.9f,0.001\n", i, i + 1, 2.0 * M_PI / w0 + 1e-3 * g(rng));
    csv += row;
  }
  ov.push_back({"resync.measurement_csv_path", write_temp("lightcurve.csv", csv)});
  scn = scenario::load_scenario(scn_path, ov);
  const mission::TargetModel model(scn);
  const auto r = mission::run_inproc(scn, model, mission::stop_rule(scn), 1);
  EXPECT_EQ(r.resync_stats.file_delivered, 14u);  // the last one arrives at 15 s, after the run
  EXPECT_EQ(r.resync_stats.estimator.late, 14u);
  const auto& last = r.resync.back();
  const double err = std::abs(last.omega_twin_B_rad_s.norm() - last.omega_true_B_rad_s.norm()) /
                     last.omega_true_B_rad_s.norm();
  EXPECT_LT(err, 0.01);
  EXPECT_GT(r.resync.front().rate_error_rel, 0.16);
}
