// --set overrides: parsing, reflection walk, error messages, and atomicity.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <google/protobuf/util/message_differencer.h>

#include "scenario_test_util.hpp"

namespace despin::scenario {
namespace {

using test::error_of;
using ::testing::HasSubstr;

TEST(ScenarioParseOverride, SplitsAtFirstEquals) {
  const Override o = parse_override("optimiser.merit_expression=Lz==0");
  EXPECT_EQ(o.path, "optimiser.merit_expression");
  EXPECT_EQ(o.value, "Lz==0");
  EXPECT_EQ(parse_override("target.name=").value, "");
}

TEST(ScenarioParseOverride, RejectsMalformed) {
  EXPECT_THAT(error_of([] { parse_override("laser.rep_rate_hz"); }), HasSubstr("no '=' found"));
  EXPECT_THAT(error_of([] { parse_override("=3"); }), HasSubstr("empty field path"));
  EXPECT_THAT(error_of([] { parse_override("laser..m2=3"); }), HasSubstr("empty component"));
}

TEST(ScenarioOverrides, RepRateApplied) {
  const LoadedScenario s = test::load_reference({parse_override("laser.rep_rate_hz=100")});
  EXPECT_EQ(s.rep_rate_hz, 100.0);
  EXPECT_EQ(s.proto.laser().rep_rate_hz(), 100.0);
  EXPECT_EQ(s.jitter_1.dt_s, 1.0 / 100.0);  // the derived default follows
  EXPECT_DOUBLE_EQ(s.beam.pulse_energy_J, 0.42);  // nothing else moves
}

TEST(ScenarioOverrides, EveryScalarKind) {
  const LoadedScenario s = test::load_reference({
      {"run.seed", "18446744073709551615"},           // uint64 max
      {"laser.rays_per_pulse", "5000"},                // int32
      {"optimiser.robust", "true"},                    // bool
      {"run.pacing", "PACING_SCALED"},                 // enum by name
      {"run.mode", "1"},                               // enum by number
      {"target.name", "F11"},                          // string
      {"laser.profile.kind", "PROFILE_SUPER_GAUSSIAN"},
      {"laser.profile.super_gaussian_order", "6"},
  });
  EXPECT_EQ(s.proto.run().seed(), 18446744073709551615ull);
  EXPECT_EQ(s.beam.rays_per_pulse, 5000);
  EXPECT_TRUE(s.proto.optimiser().robust());
  EXPECT_EQ(s.proto.run().pacing(), PACING_SCALED);
  EXPECT_EQ(s.proto.run().mode(), RUN_MODE_DISTRIBUTED);
  EXPECT_EQ(s.proto.target().name(), "F11");
  EXPECT_EQ(s.beam.profile, physics::ProfileKind::kSuperGaussian);
  EXPECT_EQ(s.beam.super_gaussian_order, 6.0);
}

TEST(ScenarioOverrides, OneofMemberSwitchesTheOneof) {
  // Setting a field of omega_BN_B_rad_s replaces the file's spin, as writing it would.
  const LoadedScenario s = test::load_reference({{"target.omega_BN_B_rad_s.x", "0.25"}});
  EXPECT_FALSE(s.proto.target().has_spin());
  EXPECT_EQ(s.initial_state.omega_BN_B, Vec3(0.25, 0.0, 0.0));
}

TEST(ScenarioOverrides, BadPathNamesPathAndAvailableFields) {
  const std::string msg = error_of([] { test::load_reference({{"laser.rep_rat_hz", "100"}}); });
  EXPECT_THAT(msg, HasSubstr("override 'laser.rep_rat_hz=100': bad path 'laser.rep_rat_hz': no field "
                             "'rep_rat_hz' in laser (despin.scenario.Laser)"));
  EXPECT_THAT(msg, HasSubstr("available fields: wavelength_nm, pulse_energy_J, pulse_length_ns, "
                             "rep_rate_hz"));
  EXPECT_THAT(error_of([] { test::load_reference({{"lazer.m2", "1"}}); }),
              HasSubstr("no field 'lazer' in despin.scenario.Scenario"));
  EXPECT_THAT(error_of([] { test::load_reference({{"laser.m2.x", "1"}}); }),
              HasSubstr("'laser.m2' is a double, not a message"));
  EXPECT_THAT(error_of([] { test::load_reference({{"laser.profile", "1"}}); }),
              HasSubstr("'laser.profile' is a message despin.scenario.BeamProfile; name one of its "
                        "fields: kind"));
  EXPECT_THAT(error_of([] { test::load_reference({{"target.material_map.mesh_material", "a"}}); }),
              HasSubstr("'target.material_map' is a repeated field"));
}

TEST(ScenarioOverrides, BadValueNamesFieldAndType) {
  EXPECT_THAT(error_of([] { test::load_reference({{"laser.rep_rate_hz", "fast"}}); }),
              HasSubstr("bad value 'fast' for field 'laser.rep_rate_hz' of type double"));
  EXPECT_THAT(error_of([] { test::load_reference({{"laser.rays_per_pulse", "2.5"}}); }),
              HasSubstr("bad value '2.5' for field 'laser.rays_per_pulse' of type int32"));
  EXPECT_THAT(error_of([] { test::load_reference({{"laser.rays_per_pulse", "3000000000"}}); }),
              HasSubstr("of type int32"));
  EXPECT_THAT(error_of([] { test::load_reference({{"run.seed", "-1"}}); }),
              HasSubstr("bad value '-1' for field 'run.seed' of type uint64"));
  EXPECT_THAT(error_of([] { test::load_reference({{"optimiser.robust", "yes"}}); }),
              HasSubstr("of type bool"));
  EXPECT_THAT(error_of([] { test::load_reference({{"laser.profile.kind", "PROFILE_ROUND"}}); }),
              HasSubstr("of type enum despin.scenario.ProfileKind (PROFILE_GAUSSIAN, PROFILE_TOP_HAT, "
                        "PROFILE_SUPER_GAUSSIAN, PROFILE_TABULATED)"));
}

TEST(ScenarioOverrides, FailedOverrideLeavesMessageUntouched) {
  // The walk would select the spin member of the oneof before failing at '.x'; the root
  // must still hold its omega afterwards.
  Scenario proto;
  proto.mutable_target()->mutable_omega_bn_b_rad_s()->set_z(0.5);
  const Scenario before = proto;
  Problems problems("test");
  EXPECT_FALSE(apply_override(proto, {"target.spin.period_s.x", "1"}, problems));
  EXPECT_EQ(problems.size(), 1u);
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(proto, before));
  EXPECT_TRUE(proto.target().has_omega_bn_b_rad_s());
  EXPECT_TRUE(apply_override(proto, {"target.spin.period_s", "3"}, problems));
  EXPECT_EQ(proto.target().spin().period_s(), 3.0);
}

TEST(ScenarioOverrides, AllOverrideProblemsReportedWithValueProblems) {
  try {
    test::load_reference({{"laser.nope", "1"}, {"laser.m2", "x"}, {"laser.pulse_energy_J", "-1"}});
    FAIL() << "expected a ScenarioError";
  } catch (const ScenarioError& e) {
    ASSERT_EQ(e.problems().size(), 3u) << e.what();
    EXPECT_THAT(e.problems()[0], HasSubstr("no field 'nope'"));
    EXPECT_THAT(e.problems()[1], HasSubstr("bad value 'x' for field 'laser.m2'"));
    EXPECT_THAT(e.problems()[2], HasSubstr("laser.pulse_energy_J = -1 J"));
  }
}

}  // namespace
}  // namespace despin::scenario
