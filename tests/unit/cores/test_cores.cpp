// Twin and jitter cores: the pulse-cycle pieces wired by both the in-process and DDS runs.
#include <gtest/gtest.h>

#include <cmath>

#include "mission/cores/jitter_core.hpp"
#include "mission/cores/twin_core.hpp"

using despin::Mat3;
using despin::Vec3;
using namespace despin::mission;

namespace {
TwinConfig dmsp_twin() {
  TwinConfig c;
  c.inertia_B_kgm2 = Vec3(1500, 1700, 460).asDiagonal();
  c.initial.omega_BN_B = Vec3(0, 0, 2 * M_PI / 7.6);
  c.rep_rate_hz = 50.0;
  return c;
}
}  // namespace

TEST(TwinCore, AppliesTheImpulseThenPropagatesOnePulsePeriod) {
  TwinCore twin(dmsp_twin());
  const TwinState s0 = twin.state();
  EXPECT_EQ(s0.seq, 0u);
  EXPECT_NEAR(s0.L_N_kgm2_s.z(), 380.29, 0.01);
  const Vec3 dL_N(0, 0, -1e-3);
  twin.step(dL_N);
  const TwinState s1 = twin.state();
  EXPECT_EQ(s1.seq, 1u);
  EXPECT_DOUBLE_EQ(s1.t_s, 0.02);
  // Torque-free between pulses: L_N after the step is L_N before plus the kick, exactly
  // up to round-off of the propagation.
  EXPECT_NEAR((s1.L_N_kgm2_s - (s0.L_N_kgm2_s + dL_N)).norm(), 0.0, 1e-11);
  // Spin about a principal axis stays there: the attitude turned by ω·dt about z.
  const double angle = 2.0 * std::atan2(s1.q_BN.vec().norm(), s1.q_BN.w());
  EXPECT_NEAR(angle, (s0.omega_BN_B_rad_s.z() + (-1e-3 / 460.0)) * 0.02, 1e-12);
}

// A killed twin's successor restores the checkpointed state and must continue bit for bit.
TEST(TwinCore, RestoredStateContinuesBitIdentically) {
  TwinConfig c = dmsp_twin();
  c.initial.omega_BN_B = Vec3(0.05, -0.02, 2 * M_PI / 7.6);  // tumbling: every component moves
  TwinCore a(c), b(c);
  const Vec3 kick(2e-4, -1e-4, -3e-4);
  for (int i = 0; i < 7; ++i) a.step(kick);
  const TwinState at = a.state();
  b.restore(at.seq, at.q_BN, at.omega_BN_B_rad_s);
  for (int i = 0; i < 5; ++i) {
    a.step(kick);
    b.step(kick);
  }
  const TwinState x = a.state(), y = b.state();
  EXPECT_EQ(y.seq, 12u);
  EXPECT_EQ(x.t_s, y.t_s);
  EXPECT_EQ(x.q_BN.coeffs(), y.q_BN.coeffs());
  EXPECT_EQ(x.omega_BN_B_rad_s, y.omega_BN_B_rad_s);
  EXPECT_EQ(x.L_N_kgm2_s, y.L_N_kgm2_s);
}

TEST(TwinCore, ResetReturnsToTheInitialState) {
  TwinCore twin(dmsp_twin());
  for (int i = 0; i < 10; ++i) twin.step(Vec3(1e-4, 0, -1e-4));
  twin.reset();
  EXPECT_EQ(twin.state().seq, 0u);
  EXPECT_EQ(twin.state().omega_BN_B_rad_s, dmsp_twin().initial.omega_BN_B);
}

TEST(JitterCore, SamePulseSameDisturbanceWhateverTheOrder) {
  JitterConfig c;
  c.angle_1 = {40e-6, 0.05, 0.02};
  c.angle_2 = {40e-6, 0.05, 0.02};
  c.servicer_position = {0.01, 10.0, 0.02};
  c.target_position = {0.02, 10.0, 0.02};
  c.seed = 42;
  JitterCore a(c), b(c);
  const auto a7 = a.at(7);
  for (uint64_t k = 0; k < 20; ++k) b.at(k);
  const auto b7 = b.at(7);  // asked after later pulses: recomputed, identical
  EXPECT_EQ(a7.jitter_angle_1_rad, b7.jitter_angle_1_rad);
  EXPECT_EQ(a7.jitter_angle_2_rad, b7.jitter_angle_2_rad);
  EXPECT_EQ(a7.servicer_offset_N_m, b7.servicer_offset_N_m);
  EXPECT_EQ(a7.target_offset_N_m, b7.target_offset_N_m);
  EXPECT_NE(a7.jitter_angle_1_rad, a7.jitter_angle_2_rad);  // independent streams
  JitterConfig other = c;
  other.seed = 43;
  EXPECT_NE(JitterCore(other).at(7).jitter_angle_1_rad, a7.jitter_angle_1_rad);
}

TEST(JitterCore, ZeroSigmaIsExactlyZeroAndPointingRmsAddsInQuadrature) {
  JitterConfig c;  // all sigmas 0
  JitterCore j(c);
  const auto d = j.at(123);
  EXPECT_EQ(d.jitter_angle_1_rad, 0.0);
  EXPECT_EQ(d.servicer_offset_N_m, Vec3::Zero());
  c.angle_1.sigma = 30e-6;
  c.angle_2.sigma = 30e-6;
  c.servicer_position.sigma = 80 * 40e-6;  // 40 µrad at 80 m
  EXPECT_NEAR(JitterCore(c).pointing_rms_rad(80.0), 50e-6, 1e-15);
}
