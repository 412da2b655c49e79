// The pulse join: one rule for every stream (in-process, supervisor, recording). Each case
// builds the streams by hand and checks the whole joined table, not one row.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "mission/runs/pulse_join.hpp"

using despin::Vec3;
using namespace despin;
using namespace despin::mission;

namespace {

TwinState state(uint64_t k) {
  TwinState s;
  s.seq = k;
  s.t_s = k / 50.0;
  s.omega_BN_B_rad_s = Vec3(0, 0, 0.8 - 1e-4 * k);
  s.L_N_kgm2_s = Vec3(0, 0, 380.0 - 0.01 * k);
  return s;
}
optimise::AimDecision aim(uint64_t k) {
  optimise::AimDecision a;
  a.seq = k;
  a.hold_fire = false;
  a.aim_dir_N = Vec3(1, 0, 1e-3 * k).normalized();
  a.aim_point_B_m = Vec3(0.1 * k, 0.2, -0.3);
  return a;
}
trace::PulseOutput result(uint64_t k) {
  trace::PulseOutput r;
  r.delta_L_N_kgm2_s = Vec3(1e-6, -2e-6, -3e-4 - 1e-7 * k);
  r.delta_L_B_kgm2_s = Vec3(2e-6, 1e-6, -3e-4);
  r.delta_p_N_Ns = Vec3(-1e-5, 0, 0);
  r.energy_fired_J = 0.42;
  r.energy_on_target_J = 0.40;
  r.energy_missed_J = 0.02;
  r.hits = 1000 + static_cast<int>(k);
  r.hit_points.resize(3);  // not part of a record
  return r;
}

// Every sample of n pulses (state k carries pulses_applied k), shuffled, with repeats.
struct Sample {
  int kind;  // 0 state, 1 aim, 2 result
  uint64_t k;
};
std::vector<Sample> streams(uint64_t n, unsigned seed) {
  std::vector<Sample> v;
  for (uint64_t k = 0; k <= n; ++k) {
    v.push_back({0, k});
    if (k < n) v.push_back({1, k}), v.push_back({2, k});
  }
  const std::vector<Sample> repeats(v.begin(), v.begin() + 5);
  v.insert(v.end(), repeats.begin(), repeats.end());
  std::shuffle(v.begin(), v.end(), std::mt19937(seed));
  return v;
}

void feed(PulseJoiner& j, const std::vector<Sample>& v, uint64_t n) {
  for (const auto& s : v) {
    if (s.kind == 0) j.add_state(state(s.k), s.k, s.k == n);
    if (s.kind == 1) j.add_aim(s.k, aim(s.k));
    if (s.kind == 2) j.add_result(s.k, result(s.k), false);
  }
}

std::string error_of(const PulseJoiner& j) {
  try {
    j.join();
  } catch (const PulseJoinError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(PulseJoin, AnyOrderAndRepeatsGiveTheRecordsOfMakeRecord) {
  const uint64_t n = 40;
  PulseJoiner j;
  feed(j, streams(n, 7), n);
  ASSERT_TRUE(j.complete());
  const auto out = j.join();
  ASSERT_EQ(out.records.size(), n);
  EXPECT_EQ(out.deadline_misses, 0u);
  EXPECT_FALSE(out.truncated);
  for (uint64_t k = 0; k < n; ++k) {
    const trace::PulseOutput r = result(k);
    const PulseRecord want = make_record(state(k), aim(k), &r);
    const PulseRecord& got = out.records[k];
    EXPECT_EQ(got.seq, k);
    EXPECT_EQ(got.t_s, want.t_s);
    EXPECT_EQ(got.omega_BN_B_rad_s, want.omega_BN_B_rad_s);
    EXPECT_EQ(got.L_N_kgm2_s, want.L_N_kgm2_s);
    EXPECT_EQ(got.held, false);
    EXPECT_EQ(got.aim_dir_N, want.aim_dir_N);
    EXPECT_EQ(got.aim_point_B_m, want.aim_point_B_m);
    EXPECT_EQ(got.delta_L_N_kgm2_s, want.delta_L_N_kgm2_s);
    EXPECT_EQ(got.delta_L_B_kgm2_s, want.delta_L_B_kgm2_s);
    EXPECT_EQ(got.delta_p_N_Ns, want.delta_p_N_Ns);
    EXPECT_EQ(got.energy_fired_J, want.energy_fired_J);
    EXPECT_EQ(got.hits, want.hits);
  }
  EXPECT_EQ(out.first.seq, 0u);
  EXPECT_EQ(out.last.seq, n);
}

TEST(PulseJoin, TheFirstSampleOfASeqWinsOverALaterRepeat) {
  PulseJoiner j;
  j.add_state(state(0), 0, false);
  EXPECT_TRUE(j.add_aim(0, aim(0)));
  EXPECT_FALSE(j.add_aim(0, aim(5)));  // a re-sent, different sample is ignored
  EXPECT_TRUE(j.add_result(0, result(0), false));
  EXPECT_FALSE(j.add_result(0, result(9), false));
  j.add_state(state(1), 1, true);
  const auto out = j.join();
  ASSERT_EQ(out.records.size(), 1u);
  EXPECT_EQ(out.records[0].aim_point_B_m, aim(0).aim_point_B_m);
  EXPECT_EQ(out.records[0].hits, result(0).hits);
}

TEST(PulseJoin, AMissingResultOrAimOfAnAppliedPulseIsAnErrorNamingItsSeq) {
  const uint64_t n = 6;
  auto v = streams(n, 3);
  PulseJoiner a, b;
  for (const auto& s : v) {
    if (!(s.kind == 2 && s.k == 3)) {
      if (s.kind == 0) a.add_state(state(s.k), s.k, s.k == n);
      if (s.kind == 1) a.add_aim(s.k, aim(s.k));
      if (s.kind == 2) a.add_result(s.k, result(s.k), false);
    }
    if (!(s.kind == 1 && s.k == 2)) {
      if (s.kind == 0) b.add_state(state(s.k), s.k, s.k == n);
      if (s.kind == 1) b.add_aim(s.k, aim(s.k));
      if (s.kind == 2) b.add_result(s.k, result(s.k), false);
    }
  }
  EXPECT_FALSE(a.complete());
  EXPECT_EQ(a.first_gap(), "PulseResult 3 missing");
  EXPECT_EQ(error_of(a), "pulse-cycle samples lost: PulseResult 3 missing");
  EXPECT_EQ(error_of(b), "pulse-cycle samples lost: AimCommand 2 missing");
}

// The aims a dying optimiser sent to the tracer only (docs/faults.md): exactly the applied
// pulses with a fired result and no aim; not a held one (its aim may have been the operator's
// HOLD FIRE), not one without its result, not one the twin did not apply.
TEST(PulseJoin, TheAimsLostAfterFiringAreTheFiredPulsesWithoutTheirAim) {
  PulseJoiner j({.lockstep = false});
  const uint64_t n = 8;
  for (uint64_t k = 0; k <= n; ++k) {
    const uint64_t applied = k <= 6 ? k : 6;  // pulse 6 (and on) not applied by the twin
    j.add_state(state(k), applied, k == n);
    if (k == n) break;
    if (k != 2 && k != 4 && k != 5 && k != 6) j.add_aim(k, aim(k));  // 2, 4, 5, 6 lost
    if (k != 5) j.add_result(k, result(k), k == 4);                   // 4 held, 5 not fired
  }
  const std::vector<TwinState> lost = j.states_of_aims_lost_after_firing();
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0].seq, 2u);
  EXPECT_EQ(lost[0].omega_BN_B_rad_s, state(2).omega_BN_B_rad_s);
  EXPECT_EQ(j.first_gap(), "AimCommand 2 missing");
  j.add_aim(2, aim(2));  // what the supervisor then adds
  EXPECT_TRUE(j.states_of_aims_lost_after_firing().empty());
  EXPECT_EQ(j.first_gap(), "AimCommand 4 missing");  // the held one stays a gap
}

TEST(PulseJoin, ASkippedPulseIsAnErrorInLockstepAndADeadlineMissInRealTime) {
  for (bool lockstep : {true, false}) {
    PulseJoiner j({.lockstep = lockstep});
    // Pulse 1 was not applied: state 2 carries the same pulses_applied as state 1.
    j.add_state(state(0), 0, false);
    j.add_aim(0, aim(0));
    j.add_result(0, result(0), false);
    j.add_state(state(1), 1, false);
    j.add_aim(1, aim(1));  // its result came too late for the twin
    j.add_state(state(2), 1, false);
    j.add_aim(2, aim(2));
    j.add_result(2, result(2), false);
    j.add_state(state(3), 2, true);
    if (lockstep) {
      EXPECT_EQ(error_of(j), "pulse-cycle samples lost: lockstep twin skipped pulse 1");
      continue;
    }
    const auto out = j.join();
    ASSERT_EQ(out.records.size(), 3u);
    EXPECT_EQ(out.deadline_misses, 1u);
    EXPECT_EQ(out.missed_seqs, (std::vector<uint64_t>{1}));  // which one (docs/hil.md, machine latency)
    EXPECT_FALSE(out.records[0].held);
    EXPECT_TRUE(out.records[1].held);
    EXPECT_EQ(out.records[1].delta_L_N_kgm2_s, Vec3::Zero());
    EXPECT_EQ(out.records[1].energy_fired_J, 0.0);
    EXPECT_EQ(out.records[1].aim_point_B_m, aim(1).aim_point_B_m);  // what was commanded
    EXPECT_FALSE(out.records[2].held);
  }
}

TEST(PulseJoin, AHeldPulseHasItsAimAndNoImpulse) {
  PulseJoiner j;
  j.add_state(state(0), 0, false);
  optimise::AimDecision hold = aim(0);
  hold.hold_fire = true;
  j.add_aim(0, hold);
  j.add_result(0, result(0), true);  // the tracer's held result: values ignored
  j.add_state(state(1), 1, true);
  const auto out = j.join();
  ASSERT_EQ(out.records.size(), 1u);
  EXPECT_TRUE(out.records[0].held);
  EXPECT_EQ(out.records[0].delta_L_N_kgm2_s, Vec3::Zero());
  EXPECT_EQ(out.records[0].hits, 0);
}

TEST(PulseJoin, WithoutAnEndStateTheJoinFailsUnlessTruncationIsAllowed) {
  const uint64_t n = 5;
  for (bool allow : {false, true}) {
    PulseJoiner j({.allow_truncated = allow});
    for (uint64_t k = 0; k < n; ++k) {  // states 0..4 with pulses 0..3 complete; no end flag
      j.add_state(state(k), k, false);
      if (k + 1 < n) {
        j.add_aim(k, aim(k));
        j.add_result(k, result(k), false);
      }
    }
    if (!allow) {
      EXPECT_FALSE(j.complete());
      EXPECT_EQ(error_of(j), "pulse-cycle samples lost: TwinState 5 (end of run) missing");
      continue;
    }
    const auto out = j.join();
    EXPECT_TRUE(out.truncated);
    EXPECT_EQ(out.records.size(), n - 1);
    EXPECT_EQ(out.last.seq, n - 1);
  }
}

TEST(PulseJoin, ASampleBeyondTheRunsBoundIsRefused) {
  PulseJoiner j({.max_seq = 10});
  EXPECT_THROW(j.add_aim(11, aim(11)), PulseJoinError);
  try {
    j.add_state(state(12), 12, false);
  } catch (const PulseJoinError& e) {
    EXPECT_STREQ(e.what(), "TwinState with seq 12 beyond the run's 10 pulses");
  }
}
