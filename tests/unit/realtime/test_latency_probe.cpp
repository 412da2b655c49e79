// The latency probe (real threads, normal scheduling: no CAP_SYS_NICE needed), the pure
// classing of deadline misses against its stalls, and the list of other real-time processes.
#include <gtest/gtest.h>

#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <thread>

#include "realtime/latency_probe.hpp"
#include "realtime/rt_processes.hpp"
#include "realtime/stall_coincidence.hpp"

using namespace despin::realtime;

namespace {
constexpr int64_t kMs = 1'000'000;
constexpr int64_t kSlot = 10 * kMs;  // 100 Hz
}  // namespace

TEST(LatencyProbe, OneThreadPerCpuWakesEveryPeriodAndKeepsOnlyStalls) {
  ProbeOptions o;
  o.stall_ns = 0;  // every late wakeup is a "stall": the list is filled and bounded
  o.max_stalls = 5;
  LatencyProbe probe(o);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto cpus = probe.stop();
  ASSERT_EQ(cpus.size(), online_cpus().size());
  for (const auto& c : cpus) {
    // 1 ms absolute sleeps for 200 ms: at most ~200 wakeups (a stall only removes some).
    EXPECT_GE(c.wakeups, 1u);
    EXPECT_LE(c.wakeups, 201u);
    EXPECT_FALSE(c.priority_applied);  // priority 0: normal scheduling was asked for
    EXPECT_LE(c.stalls.size(), 5u);
    EXPECT_GE(c.max_late_ms, 0.0);
    EXPECT_LE(c.over_10ms, c.over_5ms);
    EXPECT_LE(c.over_5ms, c.over_2ms);
    for (const auto& s : c.stalls) {
      EXPECT_EQ(s.cpu, c.cpu);
      EXPECT_GE(s.late_ns, 0);
      EXPECT_LE(s.due_ns, monotonic_ns());
    }
  }
  EXPECT_TRUE(probe.stop().size() == cpus.size());  // a second stop returns the same threads' figures
}

TEST(StallCoincidence, GridStartIsTheEarliestStateLessItsSlots) {
  // States at t0 + k·P plus delivery; state 2 late by a stall; state 3 not seen.
  const int64_t t0 = 5'000 * kMs;
  const std::vector<int64_t> arr{t0 + 300'000, t0 + kSlot + 80'000, t0 + 2 * kSlot + 30 * kMs, -1,
                                 t0 + 4 * kSlot + 120'000};
  EXPECT_EQ(slot_grid_start(arr, kSlot), t0 + 80'000);
  EXPECT_FALSE(slot_grid_start({-1, -1}, kSlot).has_value());
}

TEST(StallCoincidence, AMissIsTheMachinesOnlyWhenItsSlotOverlapsAStall) {
  const int64_t t0 = 1'000 * kMs;
  // A 36 ms stall on CPU 1 from 3 ms into slot 100, and a 3 ms one on CPU 0 in slot 500.
  const std::vector<Stall> stalls{{1, t0 + 100 * kSlot + 3 * kMs, 36 * kMs}, {0, t0 + 500 * kSlot + 4 * kMs, 3 * kMs}};
  // Slots 100..103 end inside the first stall; 104 begins 1 ms after it; 300 is far from both.
  const MissCoincidence m = classify_misses({100, 101, 102, 103, 300, 500}, 6000, t0, kSlot, stalls, kMs);
  EXPECT_EQ(m.misses, 6u);
  EXPECT_EQ(m.coincident, 5u);
  EXPECT_EQ(m.own_seqs, (std::vector<uint64_t>{300}));
  // Slots overlapping a stall with the 1 ms margin: 100..103 (99 ends 3 ms before the first
  // stall, 104 begins as it ends) and 500.
  EXPECT_EQ(m.slots, 6000u);
  EXPECT_EQ(m.slots_with_stall, 5u);
  // The margin: the slot after the stall ends (at +39 ms = 9 ms into slot 103) is not touched,
  // slot 104 begins 1 ms after; a miss there is the software's own with a margin under 1 ms.
  EXPECT_EQ(classify_misses({104}, 6000, t0, kSlot, stalls, kMs / 2).own_seqs, (std::vector<uint64_t>{104}));
  EXPECT_EQ(classify_misses({104}, 6000, t0, kSlot, stalls, 2 * kMs).coincident, 1u);
  EXPECT_EQ(classify_misses({}, 6000, t0, kSlot, stalls, kMs).misses, 0u);
}

TEST(StallCoincidence, TheStalledSlotMaskIsTheOverlapRuleForEverySlot) {
  // Stalls at every phase of a slot, touching its ends to the nanosecond, longer than a slot,
  // before t0 and past the last slot: the mask must be, slot by slot, "[begin - margin,
  // end + margin] overlaps [due, due + late]" with strict ends, as classify_misses judges.
  const int64_t t0 = 7 * kMs + 123;
  const uint64_t slots = 400;
  std::vector<Stall> stalls{{0, t0 - 5 * kMs, 3 * kMs},                 // ends 1 ms before slot 0 - margin
                            {1, t0 + 10 * kSlot - 2 * kMs, kMs},        // ends exactly at begin_10 - margin
                            {0, t0 + 20 * kSlot + kMs, 1},              // 1 ns long
                            {1, t0 + 30 * kSlot + 3 * kMs, 45 * kMs},   // spans five slots
                            {0, t0 + 399 * kSlot + 8 * kMs, 30 * kMs}};  // runs past the last slot
  // Those five alone: slot 9 (not 10: the stall ends exactly at its widened begin), 20 (not 19:
  // its widened end is exactly the stall's start), 30..34, 399; nothing before t0.
  std::vector<bool> expected(slots, false);
  for (uint64_t k : {9, 20, 30, 31, 32, 33, 34, 399}) expected[k] = true;
  EXPECT_TRUE(slots_overlapping_stalls(slots, t0, kSlot, stalls, kMs) == expected);
  uint64_t state = 12345;
  for (int i = 0; i < 200; ++i) {  // and pseudo-random ones over the whole run
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const int64_t due = t0 - 20 * kMs + static_cast<int64_t>(state >> 20) % (static_cast<int64_t>(slots) * kSlot);
    stalls.push_back({static_cast<int>(i % 2), due, 2 * kMs + static_cast<int64_t>(state >> 44) % (30 * kMs)});
  }
  const std::vector<bool> mask = slots_overlapping_stalls(slots, t0, kSlot, stalls, kMs);
  ASSERT_EQ(mask.size(), slots);
  uint64_t with_stall = 0;
  for (uint64_t k = 0; k < slots; ++k) {
    const int64_t begin = t0 + static_cast<int64_t>(k) * kSlot - kMs, end = begin + kSlot + 2 * kMs;
    const bool overlap = std::any_of(stalls.begin(), stalls.end(),
                                     [&](const Stall& s) { return s.due_ns < end && s.due_ns + s.late_ns > begin; });
    EXPECT_EQ(mask[k], overlap) << "slot " << k;
    with_stall += overlap ? 1 : 0;
  }
  EXPECT_EQ(classify_misses({}, slots, t0, kSlot, stalls, kMs).slots_with_stall, with_stall);
  EXPECT_TRUE(slots_overlapping_stalls(slots, t0, kSlot, {}, kMs) == std::vector<bool>(slots, false));
}

TEST(RealtimeProcesses, ListsAnotherProcessAtTheLevelButNotOurOwnChildren) {
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {  // SCHED_FIFO 3 if permitted, then wait to be killed
    sched_param p{};
    p.sched_priority = 3;
    const char ok = sched_setscheduler(0, SCHED_FIFO, &p) == 0 ? 'y' : 'n';
    (void)!write(ready[1], &ok, 1);
    pause();
    _exit(0);
  }
  char ok = 'n';
  (void)!read(ready[0], &ok, 1);
  const auto listed = [&](int min_priority, pid_t self) {
    const auto all = realtime_processes(min_priority, self);
    return std::any_of(all.begin(), all.end(), [&](const RtProcess& r) { return r.pid == child; });
  };
  const bool as_other = listed(3, 1);      // seen from another process: listed
  const bool above = listed(4, 1);         // priority 3 is below the level 4
  const bool as_parent = listed(1, getpid());  // our own child: never listed
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  if (ok != 'y') GTEST_SKIP() << "SCHED_FIFO not permitted here (needs CAP_SYS_NICE)";
  EXPECT_TRUE(as_other);
  EXPECT_FALSE(above);
  EXPECT_FALSE(as_parent);
}
