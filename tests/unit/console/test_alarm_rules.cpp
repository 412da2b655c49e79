// The alarm rules of docs/console.md ("Alarms"), figure by figure from each rule's definition.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "alarm_rules.hpp"

using namespace despin::console::alarms;

namespace {

constexpr std::uint64_t kMs = 1'000'000;  // ns
constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;

ServiceBeat beat(const std::string& name, std::uint32_t state = 2) {
  ServiceBeat b;
  b.name = name;
  b.state = state;
  return b;
}

}  // namespace

TEST(AlarmRules, SilentForMoreThanTwoHeartbeatPeriodsRaisesNotAtExactlyTwo) {
  AlarmRules rules;  // default: 2 heartbeats of 0.25 s
  const std::uint64_t t0 = 1'000'000'000'000;
  rules.on_status(beat("despin-tracer"), t0);
  EXPECT_TRUE(rules.evaluate(t0 + 500 * kMs).empty());  // exactly 2 periods: not yet
  const auto raised = rules.evaluate(t0 + 500 * kMs + 1);
  ASSERT_EQ(raised.size(), 1u);
  EXPECT_EQ(raised[0].id, "service_silent/despin-tracer");
  EXPECT_EQ(raised[0].level, Level::Critical);
  EXPECT_EQ(raised[0].state, State::Raised);
  EXPECT_EQ(raised[0].limit, 0.5);
  EXPECT_EQ(raised[0].unit, "s");
  EXPECT_EQ(raised[0].raised_utc_ns, t0 + 500 * kMs + 1);
  EXPECT_TRUE(rules.evaluate(t0 + 900 * kMs).empty());  // still silent: no new sample
  rules.on_status(beat("despin-tracer"), t0 + 1000 * kMs);  // heard again
  const auto cleared = rules.evaluate(t0 + 1001 * kMs);
  ASSERT_EQ(cleared.size(), 1u);
  EXPECT_EQ(cleared[0].state, State::Cleared);
  EXPECT_EQ(cleared[0].cleared_utc_ns, t0 + 1001 * kMs);
  EXPECT_EQ(cleared[0].raised_utc_ns, t0 + 500 * kMs + 1);
}

TEST(AlarmRules, SilentLimitFollowsTheScenario) {
  Limits l = default_limits();
  l.silent_heartbeats = 3;
  AlarmRules rules(l);
  rules.on_status(beat("despin-twin"), 0);
  EXPECT_TRUE(rules.evaluate(750 * kMs).empty());
  ASSERT_EQ(rules.evaluate(750 * kMs + 1).size(), 1u);
}

TEST(AlarmRules, AStoppingServiceMayFallSilentAFailedOneIsCritical) {
  AlarmRules rules;
  rules.on_status(beat("despin-jitter", kServiceStopping), 0);
  rules.on_status(beat("despin-optimiser", kServiceFailed), 0);
  const auto on = rules.evaluate(10'000 * kMs);
  ASSERT_EQ(on.size(), 1u);  // failed, and not silent besides
  EXPECT_EQ(on[0].id, "service_failed/despin-optimiser");
  EXPECT_EQ(on[0].level, Level::Critical);
}

TEST(AlarmRules, DeadlineMissesAboveTheLimit) {
  AlarmRules rules;  // default 10
  ServiceBeat b = beat("despin-twin");
  b.deadline_misses = 10;
  rules.on_status(b, 0);
  EXPECT_TRUE(rules.evaluate(1).empty());
  b.deadline_misses = 11;
  rules.on_status(b, 2);
  const auto on = rules.evaluate(3);
  ASSERT_EQ(on.size(), 1u);
  EXPECT_EQ(on[0].id, "deadline_misses/despin-twin");
  EXPECT_EQ(on[0].level, Level::Warning);
  EXPECT_EQ(on[0].value, 11.0);
  EXPECT_EQ(on[0].limit, 10.0);
}

TEST(AlarmRules, AnyRecorderDropRaisesByDefaultOtherServicesDropsDoNot) {
  AlarmRules rules;
  ServiceBeat r = beat(kRecorderName), t = beat("despin-tracer");
  t.samples_dropped = 5;
  rules.on_status(t, 0);
  rules.on_status(r, 0);
  EXPECT_TRUE(rules.evaluate(1).empty());
  r.samples_dropped = 1;
  rules.on_status(r, 2);
  const auto on = rules.evaluate(3);
  ASSERT_EQ(on.size(), 1u);
  EXPECT_EQ(on[0].id, "recorder_drops/despin-recorder");
  EXPECT_EQ(on[0].value, 1.0);
}

TEST(AlarmRules, TransverseRateOffTheInitialSpinAxis) {
  AlarmRules rules;  // limit 1 deg/s
  rules.on_twin_state(0, 0.0, {0.0, 0.0, 1.0});  // spin axis +z of B
  rules.on_twin_state(1, 0.01, {0.999 * kRadPerDeg, 0.0, 0.5});
  EXPECT_NEAR(*rules.transverse_rate_deg_s(), 0.999, 1e-12);
  EXPECT_TRUE(rules.evaluate(1).empty());
  rules.on_twin_state(2, 0.02, {0.6 * kRadPerDeg, -0.8 * 1.0015 * kRadPerDeg, 0.5});
  EXPECT_NEAR(*rules.transverse_rate_deg_s(), std::hypot(0.6, 0.8 * 1.0015), 1e-12);
  const auto on = rules.evaluate(2);
  ASSERT_EQ(on.size(), 1u);
  EXPECT_EQ(on[0].id, "transverse_rate/omega_transverse");
  EXPECT_EQ(on[0].t_s, 0.02);
  Limits off = default_limits();
  off.transverse_rate_deg_s = 0;  // 0 = off
  AlarmRules quiet(off);
  quiet.on_twin_state(0, 0.0, {0.0, 0.0, 1.0});
  quiet.on_twin_state(1, 0.01, {1.0, 0.0, 1.0});
  EXPECT_TRUE(quiet.evaluate(1).empty());
}

TEST(AlarmRules, OmegaRisingIsMeasuredExactlyOneRevolutionBack) {
  // |ω| = 2π rad/s: one revolution takes 1 s. The state at t = 0 is exactly one revolution
  // before t = 1; the one at t = 0.5 (slower) must not be the reference.
  AlarmRules rules;  // limit 0.01 deg/s
  const double w = 2.0 * kPi;
  rules.on_twin_state(0, 0.0, {0.0, 0.0, w});
  rules.on_twin_state(1, 0.5, {0.0, 0.0, w - 10.0 * kRadPerDeg});
  EXPECT_FALSE(rules.omega_rise_over_revolution_deg_s());  // less than a revolution of history
  rules.on_twin_state(2, 1.0, {0.0, 0.0, w});
  EXPECT_EQ(*rules.omega_rise_over_revolution_deg_s(), 0.0);  // vs t = 0, not +10 vs t = 0.5
  EXPECT_TRUE(rules.evaluate(1).empty());
  rules.on_twin_state(3, 1.5, {0.0, 0.0, w});  // vs t = 0.5: +10 deg/s
  EXPECT_NEAR(*rules.omega_rise_over_revolution_deg_s(), 10.0, 1e-9);
  const auto on = rules.evaluate(2);
  ASSERT_EQ(on.size(), 1u);
  EXPECT_EQ(on[0].id, "omega_rising/omega_magnitude");
  EXPECT_EQ(on[0].level, Level::Warning);
  EXPECT_EQ(on[0].limit, 0.01);
}

TEST(AlarmRules, OmegaRisingByTheLimitOrFallingDoesNotRaise) {
  Limits l = default_limits();
  l.omega_rising_deg_s = 0.5;
  AlarmRules rules(l);
  const double w = 2.0 * kPi;  // 360 deg/s
  rules.on_twin_state(0, 0.0, {0.0, 0.0, w});
  rules.on_twin_state(1, 1.0, {0.0, 0.0, w + 0.25 * kRadPerDeg});  // +0.25 deg/s
  EXPECT_NEAR(*rules.omega_rise_over_revolution_deg_s(), 0.25, 1e-9);
  EXPECT_TRUE(rules.evaluate(1).empty());
  rules.on_twin_state(2, 2.0, {0.0, 0.0, w - 1.0 * kRadPerDeg});  // slowing down
  EXPECT_LT(*rules.omega_rise_over_revolution_deg_s(), 0.0);
  EXPECT_TRUE(rules.evaluate(2).empty());
}

TEST(AlarmRules, AcknowledgeThenClearThenAReturnIsANewOccurrence) {
  AlarmRules rules;
  rules.on_status(beat("despin-tracer"), 0);
  ASSERT_EQ(rules.evaluate(600 * kMs).size(), 1u);
  EXPECT_EQ(std::get<std::string>(rules.acknowledge("service_silent/nobody", "alice", 1)), "no alarm service_silent/nobody");
  const auto acked = std::get<Alarm>(rules.acknowledge("service_silent/despin-tracer", "alice", 700 * kMs));
  EXPECT_EQ(acked.state, State::Acknowledged);
  EXPECT_EQ(acked.acknowledged_by, "alice");
  EXPECT_EQ(acked.acknowledged_utc_ns, 700 * kMs);
  EXPECT_NE(std::get<std::string>(rules.acknowledge("service_silent/despin-tracer", "bob", 800 * kMs)).find("acknowledged already (by alice)"),
            std::string::npos);
  rules.on_status(beat("despin-tracer"), 900 * kMs);
  const auto cleared = rules.evaluate(901 * kMs);
  ASSERT_EQ(cleared.size(), 1u);
  EXPECT_EQ(cleared[0].state, State::Cleared);
  EXPECT_EQ(cleared[0].acknowledged_by, "alice");  // a cleared alarm keeps who acknowledged it
  const auto again = rules.evaluate(2000 * kMs);
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].state, State::Raised);
  EXPECT_EQ(again[0].acknowledged_utc_ns, 0u);
  EXPECT_EQ(again[0].raised_utc_ns, 2000 * kMs);
}

TEST(AlarmRules, AClearedAlarmNotYetAcknowledgedCanBe) {
  AlarmRules rules;
  rules.on_status(beat("despin-tracer"), 0);
  rules.evaluate(600 * kMs);
  rules.on_status(beat("despin-tracer"), 700 * kMs);
  rules.evaluate(701 * kMs);
  const auto a = std::get<Alarm>(rules.acknowledge("service_silent/despin-tracer", "alice", 800 * kMs));
  EXPECT_EQ(a.state, State::Cleared);
  EXPECT_EQ(a.acknowledged_by, "alice");
}

TEST(AlarmRules, ANewRunForgetsTheOldRunsServices) {
  AlarmRules rules;
  rules.on_status(beat("despin-plant"), 0);
  ASSERT_EQ(rules.evaluate(600 * kMs).size(), 1u);
  rules.new_run(default_limits());  // the next run has no plant
  const auto cleared = rules.evaluate(700 * kMs);
  ASSERT_EQ(cleared.size(), 1u);
  EXPECT_EQ(cleared[0].state, State::Cleared);
}

TEST(AlarmRules, LimitsFromTheAnnouncedScenario) {
  const Limits l = limits_from_scenario_text("name: \"x\"\nalarms { silent_heartbeats: 3 transverse_rate_deg_s: 0.25 }\n");
  EXPECT_EQ(l.silent_heartbeats, 3.0);
  EXPECT_EQ(l.transverse_rate_deg_s, 0.25);
  EXPECT_EQ(l.deadline_misses, 10u);  // defaults for the rest
  EXPECT_EQ(l.recorder_drops, 0u);
  EXPECT_EQ(l.omega_rising_deg_s, 0.01);
  EXPECT_THROW(limits_from_scenario_text("alarms { silent_heartbeats: }"), std::invalid_argument);
}

TEST(AlarmRules, TheWatchersOwnStallIsNotTheServicesSilence) {
  AlarmRules rules;
  rules.on_status(beat("despin-tracer"), 0);
  rules.own_loop_stalled(2000 * kMs);  // the console's loop did not run for 2 s
  EXPECT_TRUE(rules.evaluate(2000 * kMs + 500 * kMs).empty());
  EXPECT_EQ(rules.evaluate(2000 * kMs + 500 * kMs + 1).size(), 1u);
}
