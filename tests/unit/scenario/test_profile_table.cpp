// Tabulated beam profile CSV loading through the scenario.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_test_util.hpp"

namespace despin::scenario {
namespace {

using test::error_of;
using ::testing::HasSubstr;

TEST(ScenarioProfileTable, GaussianGridLoaded) {
  const LoadedScenario s = test::load_reference({{"laser.profile.kind", "PROFILE_TABULATED"},
                                                 {"laser.profile.table_path", test::data("gaussian_profile.csv")}});
  EXPECT_EQ(s.beam.profile, physics::ProfileKind::kTabulated);
  const auto& t = s.beam.table;
  ASSERT_EQ(t.nx, 5);
  ASSERT_EQ(t.ny, 5);
  ASSERT_EQ(t.values.size(), 25u);
  EXPECT_EQ(t.half_extent, 2.0);  // default
  EXPECT_EQ(t.values[2 * 5 + 2], 1.0);  // centre
  // values[iy * nx + ix] = exp(−2 (ξ² + η²)) to the file's 6 digits, ξ = ix − 2, η = iy − 2.
  for (int iy = 0; iy < 5; ++iy)
    for (int ix = 0; ix < 5; ++ix) {
      const double xi = ix - 2, eta = iy - 2;
      EXPECT_NEAR(t.values[iy * 5 + ix] / std::exp(-2.0 * (xi * xi + eta * eta)), 1.0, 1e-5);
    }
}

TEST(ScenarioProfileTable, BadCellsLocated) {
  const std::string csv = test::data("bad_profile.csv");
  const std::string msg = error_of([&] {
    test::load_reference({{"laser.profile.kind", "PROFILE_TABULATED"}, {"laser.profile.table_path", csv}});
  });
  EXPECT_THAT(msg, HasSubstr(csv + ":3:5: 'x' is not a number"));
  EXPECT_THAT(msg, HasSubstr(csv + ":4:1: row has 2 values, the first row has 3"));
}

TEST(ScenarioProfileTable, MissingTableAndBadExtent) {
  const std::string msg = error_of([] {
    test::load_reference({{"laser.profile.kind", "PROFILE_TABULATED"},
                          {"laser.profile.table_half_extent", "0"}});
  });
  EXPECT_THAT(msg, HasSubstr("laser.profile.table_half_extent = 0: allowed range (0, inf)"));
  EXPECT_THAT(msg, HasSubstr("laser.profile.table_path: empty"));
}

TEST(ScenarioProfileTable, SuperGaussianOrderDefaultAndRange) {
  const LoadedScenario s = test::load_reference({{"laser.profile.kind", "PROFILE_SUPER_GAUSSIAN"}});
  EXPECT_EQ(s.beam.super_gaussian_order, 4.0);
  EXPECT_THAT(error_of([] {
                test::load_reference({{"laser.profile.kind", "PROFILE_SUPER_GAUSSIAN"},
                                      {"laser.profile.super_gaussian_order", "1.5"}});
              }),
              HasSubstr("laser.profile.super_gaussian_order = 1.5: allowed range [2, 100]"));
}

}  // namespace
}  // namespace despin::scenario
