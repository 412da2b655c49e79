// The service kit, driven through the ports of real services in one process (service_tester.hpp):
// the jitter service's disturbances are the core's bit for bit, the tracer matches its three
// inputs by seq whatever their order and fires exactly what the in-process chain fires, the
// shell follows PAUSE / RESUME / STOP, and an endpoint the topology does not give is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "jitter_service.hpp"
#include "mission/cores/core_configs.hpp"
#include "mission/cores/firing_chain.hpp"
#include "service_tester.hpp"
#include "tracer_service.hpp"
#include "twin_service.hpp"
#include "wire/wire_convert.hpp"

using namespace despin;
using services::testing::ServiceTester;

namespace {

const std::string kScenario = DESPIN_SOURCE_DIR "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

scenario::LoadedScenario load() { return scenario::load_scenario(kScenario); }

// TwinState k of a spinning target (what the twin would publish), attitude turning with k.
mission::TwinState state(const scenario::LoadedScenario& scn, uint64_t k) {
  mission::TwinState s;
  s.seq = k;
  s.t_s = k / scn.rep_rate_hz;
  s.omega_BN_B_rad_s = scn.initial_state.omega_BN_B;
  s.q_BN = Quat(Eigen::AngleAxisd(0.0165 * static_cast<double>(k), Vec3::UnitZ()));
  return s;
}

template <class T>
std::optional<T> take_seq(dds::Reader<T>& r, uint64_t seq, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (auto s = r.take(std::chrono::milliseconds(50)); s && s->seq() == seq) return s;
  }
  return std::nullopt;
}

}  // namespace

TEST(ServiceKit, JitterServicePublishesTheCoresDisturbanceBitForBit) {
  const auto scn = load();
  ServiceTester<services::JitterService> t(kScenario, 205);
  auto& states = t.input<despin::TwinState>();
  auto& out = t.output<despin::PointingDisturbance>();
  t.start();
  mission::JitterCore core(mission::jitter_config(scn, scn.proto.run().seed()));
  std::vector<uint64_t> seqs{0, 1, 2, 3, 4, 5, 6, 7};
  std::shuffle(seqs.begin(), seqs.end(), std::mt19937(5));  // any order: counter-based noise
  for (uint64_t k : seqs) {
    states.write(services::to_wire(state(scn, k), scn.proto.target().name()));
    const auto d = take_seq(out, k, std::chrono::seconds(10));
    ASSERT_TRUE(d) << "no PointingDisturbance " << k;
    const trace::Disturbance want = core.at(k);
    EXPECT_EQ(d->jitter_angle_1_rad(), want.jitter_angle_1_rad) << k;
    EXPECT_EQ(d->jitter_angle_2_rad(), want.jitter_angle_2_rad) << k;
    const trace::Disturbance got = services::from_wire(*d);
    EXPECT_EQ(got.servicer_offset_N_m, want.servicer_offset_N_m) << k;
    EXPECT_EQ(got.target_offset_N_m, want.target_offset_N_m) << k;
  }
  EXPECT_EQ(t.stop(), 0);
}

TEST(ServiceKit, TracerMatchesItsInputsBySeqAndFiresAsTheInProcessChain) {
  const auto full = load();
  const mission::TargetModel model(full);
  mission::FiringChain full_chain(full, model);  // the in-process chain
  mission::JitterCore jitter(mission::jitter_config(full, 1));
  ServiceTester<services::TracerService> t(kScenario, 206);
  auto& states = t.input<despin::TwinState>();
  auto& aims = t.input<despin::AimCommand>();
  auto& dists = t.input<despin::PointingDisturbance>();
  auto& out = t.output<despin::PulseResult>();
  t.start();
  const std::string id = full.proto.target().name();
  for (uint64_t k = 0; k < 4; ++k) {
    const mission::TwinState s = state(full, k);
    optimise::AimDecision a;
    a.seq = k;
    a.hold_fire = false;
    a.aim_dir_N = (-full.laser_position_N_m + Vec3(0, 0.2 - 0.1 * k, 0.1)).normalized();
    const trace::Disturbance d = jitter.at(k);
    // Inputs in a different order each pulse: the tracer matches them by seq.
    if (k % 2 == 0) {
      aims.write(services::to_wire(a, s.t_s, id));
      dists.write(services::to_wire(d, k, s.t_s, id));
      states.write(services::to_wire(s, id));
    } else {
      states.write(services::to_wire(s, id));
      dists.write(services::to_wire(d, k, s.t_s, id));
      aims.write(services::to_wire(a, s.t_s, id));
    }
    const auto r = take_seq(out, k, std::chrono::seconds(20));
    ASSERT_TRUE(r) << "no PulseResult " << k;
    const auto want = full_chain.fire(s, a, d);
    ASSERT_TRUE(want);
    const trace::PulseOutput got = services::from_wire(*r);
    EXPECT_EQ(got.delta_L_N_kgm2_s, want->delta_L_N_kgm2_s) << k;
    EXPECT_EQ(got.delta_p_N_Ns, want->delta_p_N_Ns) << k;
    EXPECT_EQ(got.hits, want->hits) << k;
    // The energy books balance: fired = clipped + on target + restricted + missed.
    EXPECT_NEAR(got.energy_fired_J,
                got.energy_clipped_J + got.energy_on_target_J + got.energy_restricted_J + got.energy_missed_J,
                1e-12 * got.energy_fired_J);
  }
  EXPECT_EQ(t.stop(), 0);
}

TEST(ServiceKit, TwinAppliesEachPulseResultAsTheCoreDoesAndEndsTheRun) {
  const auto scn = scenario::load_scenario(kScenario, {{"run.pulses", "3"}});
  const mission::TargetModel model(scn);
  mission::TwinCore core(mission::twin_config(scn, model));
  ServiceTester<services::TwinService> t(kScenario, 209, {}, {"run.pulses=3"});
  auto& results = t.input<despin::PulseResult>();
  auto& states = t.output<despin::TwinState>(0);  // the twin awaits its three readers
  t.output<despin::TwinState>(1);
  t.output<despin::TwinState>(2);
  t.start();
  const std::string id = scn.proto.target().name();
  for (uint64_t k = 0; k <= 3; ++k) {
    const auto s = take_seq(states, k, std::chrono::seconds(10));
    ASSERT_TRUE(s) << "no TwinState " << k;
    const mission::TwinState want = core.state();
    const mission::TwinState got = services::from_wire(*s);
    EXPECT_EQ(got.omega_BN_B_rad_s, want.omega_BN_B_rad_s) << k;
    EXPECT_EQ(got.L_N_kgm2_s, want.L_N_kgm2_s) << k;
    EXPECT_EQ(got.q_BN.coeffs(), want.q_BN.coeffs()) << k;
    EXPECT_EQ(s->pulses_applied(), k);
    EXPECT_EQ(s->end_of_run(), k == 3) << k;
    if (k == 3) break;
    trace::PulseOutput p;
    p.delta_L_N_kgm2_s = Vec3(1e-4 * k, -2e-4, -3e-3);
    results.write(services::to_wire(&p, k, s->t_s(), id));
    core.step(p.delta_L_N_kgm2_s);
  }
  EXPECT_EQ(t.stop(), 0);
}

TEST(ServiceKit, TheShellFollowsPauseResumeAndStop) {
  ServiceTester<services::JitterService> t(kScenario, 207);
  t.input<despin::TwinState>();
  t.output<despin::PointingDisturbance>();
  t.start();
  t.wait_for_state(despin::SERVICE_RUNNING, std::chrono::seconds(10));
  t.command(despin::RUN_PAUSE);
  t.wait_for_state(despin::SERVICE_PAUSED, std::chrono::seconds(10));
  t.command(despin::RUN_RESUME);
  t.wait_for_state(despin::SERVICE_RUNNING, std::chrono::seconds(10));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(t.stop(), 0);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(8));  // STOP, not a timeout
}

TEST(ServiceKit, AnEndpointTheTopologyDoesNotGiveIsRefused) {
  dds::Participant p(services::testing::tester_participant(208, "kit-test"));
  services::Wakeup wakeup;
  services::ServiceOptions o;
  o.scenario_path = kScenario;
  services::ServiceShell shell(p, "despin-jitter", o, wakeup);
  shell.obtain_scenario();
  dds::Reader<despin::PulseResult> not_mine(p);
  try {
    shell.missing_writers(not_mine);
    FAIL() << "no error";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "despin-jitter reads PulseResult but deploy/topology/despin.topology does not say so");
  }
  // Its own input: the twin is its one TwinState writer; the supervisor is an observer of its output.
  dds::Reader<despin::TwinState> mine(p);
  EXPECT_EQ(shell.missing_writers(mine), "TwinState writers: despin-twin (0 of 1 matched)");
  dds::Writer<despin::PointingDisturbance> out(p);
  EXPECT_EQ(shell.missing_readers(out), "PointingDisturbance readers: despin, despin-tracer (0 of 2 matched)");
}

TEST(ServiceKit, AnAnnouncementWhoseHashDoesNotMatchIsRefused) {
  try {
    services::load_scenario_text("name: \"x\"\n", 12345, "kit-test");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("scenario_hash does not match the text (12345 announced"), std::string::npos)
        << e.what();
  }
}
