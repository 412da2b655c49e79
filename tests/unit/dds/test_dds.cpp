// test_dds: despin's Fast DDS types and helpers over the loopback profile.
//
// Every test runs with deploy/dds/fastdds-loopback.xml loaded (FASTRTPS_DEFAULT_PROFILES_FILE
// set before any participant exists) on its own domain in 100..200 (DESPIN_DOMAIN_ID), so
// concurrent test processes do not hear each other.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>

#include "dds/loopback_guard.hpp"
#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/scenario_hash.hpp"
#include "dds/writer.hpp"
#include "sample_bits.hpp"

extern char** environ;

namespace despin::dds {
namespace {

using namespace std::chrono_literals;
using test::same_bits;
using test::TrickyDoubles;

const std::string kLoopbackProfile = std::string(DESPIN_SOURCE_DIR) + "/deploy/dds/fastdds-loopback.xml";

// Loads the loopback profile and picks this process's domain before any participant.
class LoopbackEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", kLoopbackProfile.c_str(), 1);
    const int domain = 100 + static_cast<int>(::getpid() % 101);
    ::setenv("DESPIN_DOMAIN_ID", std::to_string(domain).c_str(), 1);
  }
};
const auto* const kEnv = ::testing::AddGlobalTestEnvironment(new LoopbackEnvironment);

ParticipantOptions named(std::string name) {
  ParticipantOptions o;
  o.name = std::move(name);
  return o;
}

std::string unique_target() { return "test-target-" + std::to_string(::getpid()); }

// Writes `sent` from one participant, takes it from another one's reader of the same topic.
template <class T>
T round_trip(const T& sent) {
  Participant pub_side(named("test_dds_writer"));
  Participant sub_side(named("test_dds_reader"));
  Reader<T> reader(sub_side);
  Writer<T> writer(pub_side);
  EXPECT_TRUE(writer.wait_for_readers(1, 10s)) << writer.topic_name();
  writer.write(sent);
  auto got = reader.take(10s);
  EXPECT_TRUE(got.has_value()) << "no sample on " << reader.topic_name();
  return got.value_or(T{});
}

// ---- types: every double survives bit-identically -------------------------------------

TEST(PulseCycleTypes, TwinStateDoublesSurviveBitIdentically) {
  TrickyDoubles d(1);
  TwinState s;
  s.seq(0xfedcba9876543210ULL);
  s.t_s(d.next());
  s.target_id(unique_target());
  s.q_BN_wxyz(d.array<4>());
  s.omega_BN_B_rad_s(d.array<3>());
  s.L_N_kgm2_s(d.array<3>());
  s.rotational_energy_J(d.next());
  s.coupling_scale(d.next());
  s.pulses_applied(42);
  s.hold(true);
  s.capture_reached(false);
  s.end_of_run(true);
  const TwinState r = round_trip(s);
  EXPECT_EQ(r.seq(), s.seq());
  EXPECT_TRUE(same_bits(r.t_s(), s.t_s()));
  EXPECT_EQ(r.target_id(), s.target_id());
  EXPECT_TRUE(same_bits(r.q_BN_wxyz(), s.q_BN_wxyz()));
  EXPECT_TRUE(same_bits(r.omega_BN_B_rad_s(), s.omega_BN_B_rad_s()));
  EXPECT_TRUE(same_bits(r.L_N_kgm2_s(), s.L_N_kgm2_s()));
  EXPECT_TRUE(same_bits(r.rotational_energy_J(), s.rotational_energy_J()));
  EXPECT_TRUE(same_bits(r.coupling_scale(), s.coupling_scale()));
  EXPECT_EQ(r.pulses_applied(), 42u);
  EXPECT_TRUE(r.hold());
  EXPECT_FALSE(r.capture_reached());
  EXPECT_TRUE(r.end_of_run());
}

TEST(PulseCycleTypes, PointingDisturbanceDoublesSurviveBitIdentically) {
  TrickyDoubles d(2);
  PointingDisturbance s;
  s.seq(7);
  s.t_s(d.next());
  s.target_id(unique_target());
  s.jitter_angle_1_rad(d.next());
  s.jitter_angle_2_rad(d.next());
  s.servicer_offset_N_m(d.array<3>());
  s.target_offset_N_m(d.array<3>());
  const PointingDisturbance r = round_trip(s);
  EXPECT_EQ(r.seq(), 7u);
  EXPECT_TRUE(same_bits(r.t_s(), s.t_s()));
  EXPECT_TRUE(same_bits(r.jitter_angle_1_rad(), s.jitter_angle_1_rad()));
  EXPECT_TRUE(same_bits(r.jitter_angle_2_rad(), s.jitter_angle_2_rad()));
  EXPECT_TRUE(same_bits(r.servicer_offset_N_m(), s.servicer_offset_N_m()));
  EXPECT_TRUE(same_bits(r.target_offset_N_m(), s.target_offset_N_m()));
}

TEST(PulseCycleTypes, AimCommandDoublesSurviveBitIdentically) {
  TrickyDoubles d(3);
  AimCommand s;
  s.seq(8);
  s.t_s(d.next());
  s.target_id(unique_target());
  s.hold_fire(true);
  s.aim_dir_N(d.array<3>());
  s.aim_point_B_m(d.array<3>());
  s.merit(d.next());
  const AimCommand r = round_trip(s);
  EXPECT_EQ(r.seq(), 8u);
  EXPECT_TRUE(r.hold_fire());
  EXPECT_TRUE(same_bits(r.t_s(), s.t_s()));
  EXPECT_TRUE(same_bits(r.aim_dir_N(), s.aim_dir_N()));
  EXPECT_TRUE(same_bits(r.aim_point_B_m(), s.aim_point_B_m()));
  EXPECT_TRUE(same_bits(r.merit(), s.merit()));
}

TEST(PulseCycleTypes, PulseResultDoublesSurviveBitIdentically) {
  const PulseResult s = test::tricky_pulse(9, unique_target(), 4);
  const PulseResult r = round_trip(s);
  EXPECT_EQ(test::pulse_mismatch(r, s), "");
}

TEST(PulseCycleTypes, RotationMeasurementDoublesSurviveBitIdentically) {
  TrickyDoubles d(5);
  RotationMeasurement s;
  s.seq(10);
  s.t_s(d.next());
  s.target_id(unique_target());
  s.source("lightcurve:tests/data/x.csv");
  s.has_omega(true);
  s.omega_BN_B_rad_s(d.array<3>());
  s.omega_cov_rad2_s2(d.array<9>());
  s.has_attitude(false);
  s.q_BN_wxyz(d.array<4>());
  s.attitude_cov_rad2(d.array<9>());
  s.has_period(true);
  s.spin_period_s(d.next());
  s.period_sigma_s(d.next());
  const RotationMeasurement r = round_trip(s);
  EXPECT_EQ(r.source(), s.source());
  EXPECT_TRUE(r.has_omega());
  EXPECT_FALSE(r.has_attitude());
  EXPECT_TRUE(r.has_period());
  EXPECT_TRUE(same_bits(r.t_s(), s.t_s()));
  EXPECT_TRUE(same_bits(r.omega_BN_B_rad_s(), s.omega_BN_B_rad_s()));
  EXPECT_TRUE(same_bits(r.omega_cov_rad2_s2(), s.omega_cov_rad2_s2()));
  EXPECT_TRUE(same_bits(r.q_BN_wxyz(), s.q_BN_wxyz()));
  EXPECT_TRUE(same_bits(r.attitude_cov_rad2(), s.attitude_cov_rad2()));
  EXPECT_TRUE(same_bits(r.spin_period_s(), s.spin_period_s()));
  EXPECT_TRUE(same_bits(r.period_sigma_s(), s.period_sigma_s()));
}

// A 256 x 256 map is 256 KiB of floats: more than one UDP datagram, so this exercises
// fragmentation and the reallocating history of the bulk profile.
TEST(PulseCycleTypes, MeritMapOfManyFragmentsSurvivesBitIdentically) {
  constexpr std::uint32_t n = 256;
  MeritMap s;
  s.seq(11);
  s.t_s(0.02);
  s.target_id(unique_target());
  s.n(n);
  s.pixel_pitch_rad(1.25e-5);
  std::vector<float> merit(n * n);
  std::vector<std::uint8_t> valid(n * n);
  for (std::uint32_t i = 0; i < n * n; ++i) {
    merit[i] = std::bit_cast<float>(0x3f800000u ^ (i * 2654435761u));  // scattered bits, NaNs too
    valid[i] = static_cast<std::uint8_t>((i * 7u) % 3u == 0u);
  }
  s.merit(merit);
  s.valid(valid);
  const MeritMap r = round_trip(s);
  ASSERT_EQ(r.n(), n);
  ASSERT_EQ(r.merit().size(), merit.size());
  ASSERT_EQ(r.valid().size(), valid.size());
  EXPECT_EQ(std::memcmp(r.merit().data(), merit.data(), merit.size() * sizeof(float)), 0);
  EXPECT_EQ(r.valid(), valid);
  EXPECT_TRUE(same_bits(r.pixel_pitch_rad(), 1.25e-5));
}

TEST(ControlTypes, RunControlAndServiceStatusRoundTrip) {
  RunControl c;
  c.seq(3);
  c.t_s(1.5);
  c.target_id(unique_target());
  c.command(RUN_PAUSE);
  const RunControl rc = round_trip(c);
  EXPECT_EQ(rc.command(), RUN_PAUSE);
  EXPECT_EQ(rc.seq(), 3u);

  ServiceStatus s;
  s.seq(12);
  s.t_s(0.25);
  s.service_name("despin-tracer");
  s.target_id(unique_target());
  s.state(SERVICE_FAILED);
  s.last_seq(11);
  s.samples_in(33);
  s.samples_out(11);
  s.deadline_misses(2);
  s.liveliness_lost(1);
  s.detail("mesh file missing");
  const ServiceStatus rs = round_trip(s);
  EXPECT_EQ(rs.service_name(), "despin-tracer");
  EXPECT_EQ(rs.state(), SERVICE_FAILED);
  EXPECT_EQ(rs.samples_in(), 33u);
  EXPECT_EQ(rs.deadline_misses(), 2u);
  EXPECT_EQ(rs.detail(), "mesh file missing");
}

// ---- QoS behaviour -------------------------------------------------------------------

// Transient-local keep-last 1: a reader created after two announcements gets exactly the
// second one. The 200 KB scenario text is fragmented on the wire.
TEST(Qos, LateJoiningReaderGetsTheLastScenarioAnnouncement) {
  Participant front_door(named("test_front_door"));
  Writer<ScenarioAnnouncement> writer(front_door);
  std::string text;
  for (int i = 0; text.size() < 200'000; ++i) text += "# line " + std::to_string(i) + "\n";
  for (std::uint64_t rev = 1; rev <= 2; ++rev) {
    ScenarioAnnouncement a;
    a.seq(rev);
    a.t_s(0.0);
    a.target_id(unique_target());
    a.scenario_text(rev == 1 ? std::string("stale") : text);
    a.scenario_hash(scenario_hash(a.scenario_text()));
    writer.write(a);
  }

  Participant late(named("test_late_service"));
  Reader<ScenarioAnnouncement> reader(late);
  const auto got = reader.take(10s);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->seq(), 2u);
  EXPECT_EQ(got->scenario_text(), text);
  EXPECT_EQ(got->scenario_hash(), scenario_hash(text));
  EXPECT_FALSE(reader.take(300ms).has_value()) << "keep-last 1 must not replay revision 1";
}

// The twin's MissionForecast writer runs a 10 ms heartbeat instead of its profile's 100 ms
// (its Cyclone readers acknowledge on a heartbeat), set at creation (Fast DDS 2.9 ignores it
// in set_qos on an enabled writer); the profile's other writers keep theirs.
TEST(Qos, AWritersHeartbeatPeriodCanBeShortenedAlone) {
  Participant p;
  Writer<despin::MissionForecast> forecast(p, topic_name<despin::MissionForecast>(),
                                           profile_name<despin::MissionForecast>(), 10ms);
  Writer<despin::TwinState> state(p);
  const auto period_ns = [](const auto& w) {
    const auto d = w.native().get_qos().reliable_writer_qos().times.heartbeatPeriod;
    return static_cast<std::int64_t>(d.seconds) * 1'000'000'000 + d.nanosec;
  };
  EXPECT_EQ(period_ns(forecast), 10'000'000);
  EXPECT_EQ(period_ns(state), 100'000'000) << "the profile's (deploy/dds/fastdds-loopback.xml)";
}

TEST(Qos, TakeReturnsNoDataAfterItsTimeout) {
  Participant p;
  Reader<AimCommand> reader(p);
  const auto t0 = std::chrono::steady_clock::now();
  const auto got = reader.take(300ms);
  const auto elapsed = std::chrono::steady_clock::now() - t0;
  EXPECT_FALSE(got.has_value());
  EXPECT_GE(elapsed, 300ms);
  EXPECT_LT(elapsed, 3s) << "take must return after its timeout, not hang";
  EXPECT_FALSE(reader.take().has_value()) << "zero timeout: poll";
}

// The health profile's 1 s deadline: a service that beats once and then falls silent is
// seen as a missed deadline on both sides within 1.5 s.
TEST(Qos, SilentServiceIsCountedAsADeadlineMiss) {
  Participant p;
  Writer<ServiceStatus> writer(p);
  Reader<ServiceStatus> reader(p);
  ASSERT_TRUE(writer.wait_for_readers(1, 10s));
  ServiceStatus s;
  s.service_name("despin-jitter");
  s.state(SERVICE_RUNNING);
  writer.write(s);
  ASSERT_TRUE(reader.take(5s).has_value());
  EXPECT_EQ(reader.status().requested_deadline_missed, 0u);
  std::this_thread::sleep_for(1500ms);
  EXPECT_GE(reader.status().requested_deadline_missed, 1u);
  EXPECT_GE(writer.status().offered_deadline_missed, 1u);
  EXPECT_EQ(writer.status().samples_written, 1u);
  EXPECT_EQ(reader.status().samples_taken, 1u);
}

TEST(Qos, UnknownProfileIsRefusedByName) {
  Participant p;
  try {
    Writer<TwinState> w(p, topic_name<TwinState>(), "despin_no_such_profile");
    FAIL() << "expected DdsError";
  } catch (const DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("despin_no_such_profile"), std::string::npos) << e.what();
  }
}

// ---- across processes: UDP on 127.0.0.1 ----------------------------------------------

// dds_echo_peer takes our PulseResults and sends them back: 3 samples cross the process
// boundary twice over the loopback UDP transport and come back bit-identical.
TEST(CrossProcess, PulseResultsEchoedByAnotherProcessAreBitIdentical) {
  const std::string in = "despin.test.EchoIn." + std::to_string(::getpid());
  const std::string out = "despin.test.EchoOut." + std::to_string(::getpid());
  Participant p(named("test_dds_echo_client"));
  Writer<PulseResult> writer(p, in);
  Reader<PulseResult> reader(p, out);

  const char* argv[] = {DDS_ECHO_PEER, in.c_str(), out.c_str(), "3", "20", nullptr};
  pid_t child = 0;
  ASSERT_EQ(::posix_spawn(&child, DDS_ECHO_PEER, nullptr, nullptr, const_cast<char**>(argv),
                          environ),
            0);
  bool ok = writer.wait_for_readers(1, 20s);
  EXPECT_TRUE(ok) << "echo peer's reader never matched";
  for (std::uint64_t k = 0; ok && k < 3; ++k) {
    const PulseResult sent = test::tricky_pulse(k, unique_target(), 100 + k);
    writer.write(sent);
    const auto back = reader.take(20s);
    ok = back.has_value();
    ASSERT_TRUE(ok) << "no echo of seq " << k;
    EXPECT_EQ(test::pulse_mismatch(*back, sent), "") << "seq " << k;
  }
  int wstatus = 0;
  if (!ok) ::kill(child, SIGTERM);
  ASSERT_EQ(::waitpid(child, &wstatus, 0), child);
  if (ok) {
    ASSERT_TRUE(WIFEXITED(wstatus));
    EXPECT_EQ(WEXITSTATUS(wstatus), 0);
  }
}

// ---- loopback guard ------------------------------------------------------------------

}  // namespace
}  // namespace despin::dds
