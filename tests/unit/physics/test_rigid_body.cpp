// Torque-free rigid body: conservation laws, the analytic axisymmetric solution, kicks.
#include <gtest/gtest.h>

#include <cmath>

#include "expect_throw.hpp"
#include "physics/rigid_body.hpp"

namespace despin::physics {
namespace {

constexpr double kPi = 3.14159265358979323846;

// DMSP 5D-2 F11 (paper §5): I = diag(1500, 1700, 460) kg m², 7.6 s spin about z, with a small
// transverse rate so the motion tumbles and the test is not a pure spin.
TEST(RigidBody, ConservesMomentumAndEnergyOverAMillionPulses) {
  RigidBodyConfig cfg;
  cfg.inertia_B_kgm2 = Vec3(1500, 1700, 460).asDiagonal();
  cfg.max_step_angle_rad = 0.02;  // one GL4 step per 20 ms interval at |ω| = 0.83 rad/s
  RigidBody body(cfg);
  RigidBodyState s;
  s.omega_BN_B = Vec3(0.01, 0.02, 2 * kPi / 7.6);
  body.reset(s);
  const double L0 = body.L_B().norm();
  const double E0 = body.rotational_energy_J();
  const Vec3 L_N0 = body.L_N();
  double worst_L = 0.0, worst_E = 0.0, worst_LN = 0.0;
  for (int i = 0; i < 1000000; ++i) {
    body.propagate(0.02);
    if (i % 1000 == 999) {
      worst_L = std::max(worst_L, std::abs(body.L_B().norm() / L0 - 1.0));
      worst_E = std::max(worst_E, std::abs(body.rotational_energy_J() / E0 - 1.0));
      worst_LN = std::max(worst_LN, (body.L_N() - L_N0).norm() / L0);
    }
  }
  EXPECT_LE(worst_L, 1e-9);
  EXPECT_LE(worst_E, 1e-9);
  EXPECT_LE(worst_LN, 1e-9);  // L_N is cubic in the state, so only order-4 accurate
  EXPECT_NEAR(body.state().q_BN.norm(), 1.0, 1e-14);
  // The state must actually have moved: ω_x, ω_y exchange energy with the tumble.
  EXPECT_GT((body.state().omega_BN_B - s.omega_BN_B).norm(), 1e-4);
}

// Axisymmetric free precession, I1 = I2: ω_z constant, (ω_x, ω_y) rotates at
// λ = (I3 − I1)/I1 · ω_z in the body frame: ω_x = W cos λt, ω_y = W sin λt.
TEST(RigidBody, AxisymmetricPrecessionMatchesAnalyticSolution) {
  const double I1 = 1000, I3 = 400, W = 0.1, wz = 1.0;
  RigidBodyConfig cfg;
  cfg.inertia_B_kgm2 = Vec3(I1, I1, I3).asDiagonal();
  RigidBody body(cfg);
  RigidBodyState s;
  s.q_BN = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()));
  s.omega_BN_B = Vec3(W, 0.0, wz);
  body.reset(s);
  const Vec3 L_N0 = body.L_N();
  const double lambda = (I3 - I1) / I1 * wz;
  double worst_w = 0.0, worst_LN = 0.0;
  for (int k = 1; k <= 5000; ++k) {  // 100 s in 20 ms pulses
    body.propagate(0.02);
    const double t = 0.02 * k;
    const Vec3 expect(W * std::cos(lambda * t), W * std::sin(lambda * t), wz);
    worst_w = std::max(worst_w, (body.state().omega_BN_B - expect).cwiseAbs().maxCoeff());
    worst_LN = std::max(worst_LN, (body.L_N() - L_N0).norm() / L_N0.norm());
  }
  EXPECT_LE(worst_w, 1e-8);   // rad/s
  EXPECT_LE(worst_LN, 1e-9);  // L_N fixed in N checks the attitude as well
}

// General triaxial tumble, shorter run: L_N stays fixed in N.
TEST(RigidBody, TriaxialAngularMomentumFixedInInertialFrame) {
  RigidBodyConfig cfg;
  cfg.inertia_B_kgm2 = Vec3(1500, 1700, 460).asDiagonal();
  RigidBody body(cfg);
  RigidBodyState s;
  s.omega_BN_B = Vec3(0.3, 0.2, 2 * kPi / 7.6);  // strongly tumbling
  body.reset(s);
  const Vec3 L_N0 = body.L_N();
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    body.propagate(0.02);
    worst = std::max(worst, (body.L_N() - L_N0).norm() / L_N0.norm());
  }
  EXPECT_LE(worst, 1e-9);
}

TEST(RigidBody, ImpulseChangesOmegaByInverseInertiaTimesDeltaL) {
  RigidBodyConfig cfg;
  cfg.inertia_B_kgm2 = Vec3(1500, 1700, 460).asDiagonal();
  RigidBody body(cfg);
  RigidBodyState s;
  s.omega_BN_B = Vec3(0.01, 0.02, 0.8);
  s.q_BN = Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()));  // body x → N y
  body.reset(s);
  body.apply_delta_L_B(Vec3(0.3, -0.2, 0.1));
  const Vec3 dw = body.state().omega_BN_B - s.omega_BN_B;
  EXPECT_LE((dw - Vec3(0.3 / 1500, -0.2 / 1700, 0.1 / 460)).cwiseAbs().maxCoeff(), 1e-15);
  // ΔL along N x is along body −y for this attitude.
  const Vec3 w1 = body.state().omega_BN_B;
  body.apply_delta_L_N(Vec3(1.0, 0.0, 0.0));
  EXPECT_LE((body.state().omega_BN_B - w1 - Vec3(0.0, -1.0 / 1700, 0.0)).cwiseAbs().maxCoeff(),
            1e-15);
}

TEST(RigidBody, ZeroDtLeavesStateUntouched) {
  RigidBody body(RigidBodyConfig{});
  RigidBodyState s;
  s.omega_BN_B = Vec3(0.1, 0.2, 0.3);
  body.reset(s);
  body.propagate(0.0);
  EXPECT_EQ(body.state().omega_BN_B, s.omega_BN_B);
  DESPIN_EXPECT_THROW_MSG(body.propagate(-1.0), std::invalid_argument, "dt_s");
}

TEST(RigidBody, RejectsUnphysicalInertia) {
  RigidBodyConfig cfg;
  cfg.inertia_B_kgm2 << 10, 1, 0, 0, 10, 0, 0, 0, 10;
  DESPIN_EXPECT_THROW_MSG(RigidBody{cfg}, std::invalid_argument, "not symmetric");
  cfg.inertia_B_kgm2 = Vec3(10, -1, 10).asDiagonal();
  DESPIN_EXPECT_THROW_MSG(RigidBody{cfg}, std::invalid_argument, "positive definite");
  cfg.inertia_B_kgm2 = Vec3(1, 1, 3).asDiagonal();
  DESPIN_EXPECT_THROW_MSG(RigidBody{cfg}, std::invalid_argument, "triangle inequality");
  cfg.inertia_B_kgm2 = Vec3(1, 1, 2).asDiagonal();  // a flat plate is the limit, allowed
  EXPECT_NO_THROW(RigidBody{cfg});
  cfg.max_step_angle_rad = 0.0;
  DESPIN_EXPECT_THROW_MSG(RigidBody{cfg}, std::invalid_argument, "max_step_angle_rad");
}

}  // namespace
}  // namespace despin::physics
