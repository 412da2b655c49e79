// ResponseGrid: node directions, bilinear lookup (periodic in azimuth, clamped in elevation),
// poses, and the spec's range checks.
#include <gtest/gtest.h>

#include <cmath>

#include "forecast/response_builder.hpp"
#include "forecast/response_grid.hpp"

using namespace despin;
using forecast::ResponseGrid;
using forecast::ResponseGridSpec;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(ResponseGrid, NodeDirectionsAreUnitAndOnTheGrid) {
  const ResponseGrid g({8, 3, -0.5, 0.5});
  EXPECT_NEAR((g.view_B(0, 1) - Vec3::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((g.view_B(2, 1) - Vec3::UnitY()).norm(), 0.0, 1e-15);
  EXPECT_NEAR(g.view_B(3, 2).z(), std::sin(0.5), 1e-15);
  EXPECT_NEAR(g.view_B(5, 0).norm(), 1.0, 1e-15);
}

TEST(ResponseGrid, BilinearPeriodicInAzimuthClampedInElevation) {
  ResponseGrid g({4, 2, -0.2, 0.2});
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 2; ++j) {
      g.node(i, j).delta_L_B_kgm2_s = Vec3(i, j, 0);
      g.node(i, j).fired = (i == 3) ? 0.0 : 1.0;
    }
  }
  // Half-way between azimuth nodes 0 and 1 at el 0: the mean of four nodes.
  const auto mid = g.at(Vec3(std::cos(kPi / 4), std::sin(kPi / 4), 0));
  EXPECT_NEAR(mid.delta_L_B_kgm2_s.x(), 0.5, 1e-12);
  EXPECT_NEAR(mid.delta_L_B_kgm2_s.y(), 0.5, 1e-12);
  // Between node 3 (az 270°) and node 0 (az 360° = 0°): wraps, and half of them fire.
  const double az = 1.75 * kPi;
  const auto wrap = g.at(Vec3(std::cos(az), std::sin(az), 0));
  EXPECT_NEAR(wrap.delta_L_B_kgm2_s.x(), 1.5, 1e-12);
  EXPECT_NEAR(wrap.fired, 0.5, 1e-12);
  // Above the band: the top row's value, not an extrapolation.
  const auto high = g.at(Vec3(1, 0, 1));
  EXPECT_NEAR(high.delta_L_B_kgm2_s.y(), 1.0, 1e-12);
  EXPECT_THROW(g.at(Vec3::Zero()), std::invalid_argument);
}

TEST(ResponseGrid, SpecOutOfRangeIsNamed) {
  auto what = [](ResponseGridSpec s) {
    try {
      ResponseGrid g(s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(what({3, 1, 0, 0}).find("azimuth_nodes = 3"), std::string::npos);
  EXPECT_NE(what({8, 0, 0, 0}).find("elevation_nodes = 0"), std::string::npos);
  EXPECT_NE(what({8, 1, -2.0, 0}).find("elevation_min_rad = -2"), std::string::npos);
  EXPECT_NE(what({8, 3, 0.1, 0.1}).find("elevation_max_rad"), std::string::npos);
}

TEST(ResponseGrid, PoseShowsTheLaserAlongTheViewDirection) {
  const Vec3 laser_N(-80, 0, 0);
  for (const Vec3& v : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0.3, -0.2, 0.9)}) {
    const Quat q = forecast::pose_for_view(v, laser_N);
    EXPECT_NEAR((q.conjugate() * laser_N.normalized() - v.normalized()).norm(), 0.0, 1e-12);
  }
  // A flat spin's attitude about z_N = z_B is what the pose reproduces for equatorial views.
  const Quat spin(Eigen::AngleAxisd(0.7, Vec3::UnitZ()));
  const Vec3 v = spin.conjugate() * laser_N.normalized();
  EXPECT_NEAR(forecast::pose_for_view(v, laser_N).angularDistance(spin), 0.0, 1e-12);
}

TEST(ResponseGrid, RollAboutTheLineOfSightIsZeroOnAFlatSpinAndRecoveredWhenTurned) {
  const Vec3 laser_N(-80.0, 0.0, 0.0);
  // A flat spin about z_B with L along z_N: roll 0 at every spin angle, also where the body's
  // +x faces the laser (the minimal rotation would be singular there).
  for (double a : {0.0, 1e-9, -1e-9, 0.3, 1.7, 3.14159, -2.0}) {
    const Quat q(Eigen::AngleAxisd(a, Vec3::UnitZ()));
    EXPECT_NEAR(forecast::roll_about_line_of_sight(q, laser_N), 0.0, 1e-9) << a;
    const Quat p = forecast::pose_for_view(q.conjugate() * laser_N.normalized(), laser_N);
    EXPECT_LT((p * Vec3::UnitZ() - Vec3::UnitZ()).norm(), 1e-9) << a;
  }
  // The same spin rolled about the line of sight: the roll comes back, with its sign.
  for (double roll : {0.02, -0.3, 1.0}) {
    for (double a : {0.0, 0.9, -2.5}) {
      const Quat q = Quat(Eigen::AngleAxisd(roll, laser_N.normalized())) * Quat(Eigen::AngleAxisd(a, Vec3::UnitZ()));
      EXPECT_NEAR(forecast::roll_about_line_of_sight(q, laser_N), roll, 1e-9) << roll << " " << a;
      const Quat p = forecast::pose_for_view(q.conjugate() * laser_N.normalized(), laser_N, roll);
      EXPECT_LT(p.angularDistance(q), 1e-9);
    }
  }
}
