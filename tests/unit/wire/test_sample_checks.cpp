// The validators of wire/sample_checks.hpp: each reason from a sample that has exactly that
// fault, and the same sample without it accepted (so no check rejects everything).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "scenario/fnv_hash.hpp"
#include "wire/rejections.hpp"
#include "wire/sample_checks.hpp"

namespace despin::services {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::string kTarget = "envisat";

despin::AimCommand good_aim(uint64_t seq = 7) {
  despin::AimCommand a;
  a.seq(seq);
  a.target_id(kTarget);
  a.aim_dir_N({0.6, 0.0, 0.8});
  return a;
}

TEST(AimCheck, AcceptsAUnitAimOfTheExpectedSeqAndTarget) {
  EXPECT_FALSE(check_aim(good_aim(), kTarget, {7, 7}));
}

TEST(AimCheck, NaNDirectionIsNonFinite) {
  auto a = good_aim();
  a.aim_dir_N({kNaN, 0.0, 1.0});
  EXPECT_EQ(check_aim(a, kTarget), "non_finite");
  a = good_aim();
  a.merit(std::numeric_limits<double>::infinity());
  EXPECT_EQ(check_aim(a, kTarget), "non_finite");
}

TEST(AimCheck, NonUnitDirectionUnlessHeld) {
  auto a = good_aim();
  a.aim_dir_N({0.6, 0.0, 0.8 + 1e-5});
  EXPECT_EQ(check_aim(a, kTarget), "non_unit");
  a.aim_dir_N({0.6, 0.0, 0.8 + 1e-9});  // rounding of a normalised double is fine
  EXPECT_FALSE(check_aim(a, kTarget));
  a.aim_dir_N({0.0, 0.0, 0.0});
  a.hold_fire(true);  // a held aim has no direction
  EXPECT_FALSE(check_aim(a, kTarget));
}

TEST(AimCheck, SeqOutsideTheWindowIsUnexpected) {
  EXPECT_EQ(check_aim(good_aim(1007), kTarget, {7, 11}), "unexpected_seq");
  EXPECT_EQ(check_aim(good_aim(6), kTarget, {7, 11}), "unexpected_seq");
  EXPECT_FALSE(check_aim(good_aim(11), kTarget, {7, 11}));
}

TEST(AimCheck, WrongTarget) {
  auto a = good_aim();
  a.target_id("other");
  EXPECT_EQ(check_aim(a, kTarget), "wrong_target");
}

TEST(PulseCheck, NaNImpulseSeqAndTarget) {
  despin::PulseResult r;
  r.seq(3);
  r.target_id(kTarget);
  EXPECT_FALSE(check_pulse(r, kTarget, {3, 3}));
  EXPECT_EQ(check_pulse(r, kTarget, {4, 4}), "unexpected_seq");
  r.delta_L_N_kgm2_s({0.0, kNaN, 0.0});
  EXPECT_EQ(check_pulse(r, kTarget, {3, 3}), "non_finite");
  r.delta_L_N_kgm2_s({0.0, 0.0, 0.0});
  r.target_id("x");
  EXPECT_EQ(check_pulse(r, kTarget, {3, 3}), "wrong_target");
}

TEST(TwinStateCheck, QuaternionMustBeUnit) {
  despin::TwinState s;
  s.target_id(kTarget);
  s.q_BN_wxyz({1.0, 0.0, 0.0, 0.0});
  EXPECT_FALSE(check_twin_state(s, kTarget));
  s.q_BN_wxyz({1.0, 0.1, 0.0, 0.0});
  EXPECT_EQ(check_twin_state(s, kTarget), "non_unit");
  s.q_BN_wxyz({1.0, 0.0, 0.0, 0.0});
  s.omega_BN_B_rad_s({0.0, 0.0, -std::numeric_limits<double>::infinity()});
  EXPECT_EQ(check_twin_state(s, kTarget), "non_finite");
}

TEST(MeritMapCheck, LengthMustBeNSquared) {
  despin::MeritMap m;
  m.target_id(kTarget);
  m.n(3);
  m.merit(std::vector<float>(9, 1.0f));
  m.valid(std::vector<uint8_t>(9, 1));
  EXPECT_FALSE(check_merit_map(m, kTarget));
  m.merit(std::vector<float>(10, 1.0f));
  EXPECT_EQ(check_merit_map(m, kTarget), "oversized");
  m.merit(std::vector<float>(9, 1.0f));
  m.valid(std::vector<uint8_t>(8, 1));
  EXPECT_EQ(check_merit_map(m, kTarget), "oversized");
  m.n(100000);  // n·n would not fit any sample
  EXPECT_EQ(check_merit_map(m, kTarget), "oversized");
}

TEST(MeasurementCheck, OnlyThePresentPartsAreJudged) {
  despin::RotationMeasurement m;
  m.target_id(kTarget);
  m.q_BN_wxyz({0.0, 0.0, 0.0, 0.0});  // absent attitude: not judged
  m.has_omega(true);
  EXPECT_FALSE(check_measurement(m, kTarget));
  m.has_attitude(true);
  EXPECT_EQ(check_measurement(m, kTarget), "non_unit");
  m.has_attitude(false);
  m.omega_BN_B_rad_s({kNaN, 0.0, 0.0});
  EXPECT_EQ(check_measurement(m, kTarget), "non_finite");
}

TEST(AnnouncementCheck, HashMustBeTheTextsFnv1a) {
  despin::ScenarioAnnouncement a;
  a.scenario_text("name: \"x\"");
  a.scenario_hash(scenario::fnv1a_64("name: \"x\""));
  EXPECT_FALSE(check_announcement(a));
  a.scenario_hash(a.scenario_hash() ^ 1);
  EXPECT_EQ(check_announcement(a), "scenario_hash");
}

TEST(RunControlCheck, StateDecidesWhatIsAllowed) {
  despin::RunControl c;
  c.target_id(kTarget);
  const RunControlState ready{false, false}, running{true, false}, paused{true, true};
  c.command(despin::RUN_RESUME);
  EXPECT_EQ(check_run_control(c, kTarget, running), "not_allowed");
  EXPECT_FALSE(check_run_control(c, kTarget, paused));
  EXPECT_FALSE(check_run_control(c, kTarget, ready));  // a late joiner's latched RESUME
  c.command(despin::RUN_PAUSE);
  EXPECT_EQ(check_run_control(c, kTarget, paused), "not_allowed");
  EXPECT_FALSE(check_run_control(c, kTarget, running));
  c.command(despin::RUN_STOP);
  EXPECT_FALSE(check_run_control(c, kTarget, running));
  const RunControlState held{true, false, true}, held_paused{true, true, true};
  c.command(despin::RUN_HOLD_FIRE);
  EXPECT_FALSE(check_run_control(c, kTarget, running));
  EXPECT_FALSE(check_run_control(c, kTarget, paused));
  EXPECT_EQ(check_run_control(c, kTarget, held), "not_allowed");
  EXPECT_FALSE(check_run_control(c, kTarget, ready));  // a late joiner's latched HOLD FIRE
  c.command(despin::RUN_RELEASE_FIRE);
  EXPECT_EQ(check_run_control(c, kTarget, running), "not_allowed");
  EXPECT_FALSE(check_run_control(c, kTarget, held));
  EXPECT_FALSE(check_run_control(c, kTarget, held_paused));
  c.command(despin::RUN_STOP);
  c.target_id("other");
  EXPECT_EQ(check_run_control(c, kTarget, running), "wrong_target");
  EXPECT_FALSE(check_run_control(c, "", running));  // before the scenario: any target
}

TEST(Rejections, CountsPerReasonAndTotal) {
  Rejections r("test");
  r.add("non_finite", "AimCommand", 1);
  r.add("non_finite", "AimCommand", 2);
  r.add("wrong_target", "PulseResult", 3);
  EXPECT_EQ(r.counts().at("non_finite"), 2u);
  EXPECT_EQ(r.counts().at("wrong_target"), 1u);
  EXPECT_EQ(r.total(), 3u);
}

}  // namespace
}  // namespace despin::services
