// The spin frame the response model measures its angles in (forecast/spin_frame.hpp,
// docs/forecast.md "The spin frame"): its axes for the five catalogue targets (figures their
// inertia tensors fix), a y_B flat spinner's view elevation and roll held still in it (they
// sweep ±90° in B), the builder's pose read back in S, and the cache key changing with it.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "forecast/response_builder.hpp"
#include "forecast/spin_frame.hpp"
#include "mission/runs/response_model.hpp"
#include "physics/rigid_body.hpp"

using namespace despin;

namespace {

constexpr double kDeg = M_PI / 180.0;
std::string scenario_path(const std::string& name) {
  return std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/" + name + ".pbtxt";
}

struct Seed {
  scenario::LoadedScenario scn;
  Mat3 inertia;
  forecast::SpinFrame frame;
};

Seed seed(const std::string& name) {
  Seed s{scenario::load_scenario(scenario_path(name)), Mat3::Zero(), {}};
  const mission::TargetModel model(s.scn);
  s.inertia = model.inertia_B_kgm2();
  s.frame = mission::response_spin_frame(s.scn, model);
  return s;
}

// A proper rotation whose z_S is an eigenvector of I, on L's side.
void expect_principal_spin_axis(const Seed& s) {
  const Mat3 R = s.frame.axes_B();
  EXPECT_NEAR((R.transpose() * R - Mat3::Identity()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  const Vec3 z = R.col(2), Iz = s.inertia * z;
  EXPECT_LT((Iz - z.dot(Iz) * z).norm(), 1e-9 * Iz.norm());
  EXPECT_GT(z.dot(s.inertia * s.scn.initial_state.omega_BN_B), 0.0);
}

forecast::RollModel angle_model() {
  return forecast::RollModel(0.05 * kDeg, 0.05 * kDeg, {-80.0, 0.0, 0.0},
                             [](int, int, double, double) { return forecast::ResponseGrid({8, 1, 0.0, 0.0}); });
}

}  // namespace

TEST(SpinFrame, SeedTargetsSpinAboutTheirPrincipalAxisNearestL) {
  // DMSP spins about z_B, a principal axis of diag(1500, 1700, 460): S = B exactly, so its model
  // numbers are those measured in B (bit-identical).
  const Seed dmsp = seed("dmsp-5d2-f11");
  EXPECT_TRUE(dmsp.frame.identity);
  EXPECT_EQ(dmsp.frame.axes_B(), Mat3::Identity());
  EXPECT_EQ(dmsp.frame.key_text(), "");
  // Zenit stage and 3U CubeSat: flat spin about +y_B (an axis of their degenerate transverse pair):
  // z_S = y_B, x_S = x_B, y_S = z_S × x_S = −z_B, exactly.
  for (const char* name : {"zenit-2-stage", "cubesat-3u"}) {
    SCOPED_TRACE(name);
    const Seed s = seed(name);
    EXPECT_FALSE(s.frame.identity);
    expect_principal_spin_axis(s);
    EXPECT_NEAR((s.frame.axes_B().col(2) - Vec3::UnitY()).norm(), 0.0, 1e-15);
    EXPECT_NEAR((s.frame.axes_B().col(0) - Vec3::UnitX()).norm(), 0.0, 1e-15);
    EXPECT_NEAR((s.frame.axes_B().col(1) + Vec3::UnitZ()).norm(), 0.0, 1e-15);
  }
  // Envisat spins about z_B, which its published tensor makes no principal axis: z_S is the
  // largest-moment axis (λ = 129 180.25 kg m²; power iteration on the tensor gives
  // (−0.019026, 0.077059, 0.996845), 4.5525° from z_B, 4.2688° from the initial L).
  const Seed envisat = seed("envisat");
  expect_principal_spin_axis(envisat);
  const Vec3 z_env = envisat.frame.axes_B().col(2);
  EXPECT_NEAR(z_env.dot(envisat.inertia * z_env), 129180.25, 0.01);
  EXPECT_NEAR(z_env.x(), -0.019026, 2e-6);
  EXPECT_NEAR(z_env.y(), 0.077059, 2e-6);
  EXPECT_NEAR(std::acos(z_env.z()) / kDeg, 4.5525, 1e-3);
  // TOPEX/Poseidon: inertia from the mesh, spin about z_B, the mesh's largest principal axis.
  const Seed topex = seed("topex-poseidon");
  expect_principal_spin_axis(topex);
  const Vec3 z_top = topex.frame.axes_B().col(2);
  const Eigen::SelfAdjointEigenSolver<Mat3> es(topex.inertia);
  EXPECT_NEAR(z_top.dot(topex.inertia * z_top), es.eigenvalues()(2), 1e-9 * es.eigenvalues()(2));
  EXPECT_LT(std::acos(std::min(1.0, z_top.z())), 1.0 * kDeg);
}

TEST(SpinFrame, AFlatSpinAboutYHoldsElevationAndRollStillInS) {
  const Seed zenit = seed("zenit-2-stage");
  forecast::RollModel in_B = angle_model(), in_S = angle_model();
  in_S.set_spin_frame(zenit.frame);
  // One revolution of the torque-free 30 s flat spin at the pulse rate.
  physics::RigidBody rb({zenit.inertia, 0.01});
  rb.reset({Quat::Identity(), Vec3(0.0, 2.0 * M_PI / 30.0, 0.0)});
  double el_lo = 1e9, el_hi = -1e9, roll_lo = 1e9, roll_hi = -1e9, el_B_lo = 1e9, el_B_hi = -1e9;
  for (int i = 0; i < 1500; ++i) {
    const forecast::ViewAngles s = in_S.angles(rb.state().q_BN), b = in_B.angles(rb.state().q_BN);
    el_lo = std::min(el_lo, s.elevation_rad), el_hi = std::max(el_hi, s.elevation_rad);
    roll_lo = std::min(roll_lo, s.roll_rad), roll_hi = std::max(roll_hi, s.roll_rad);
    el_B_lo = std::min(el_B_lo, b.elevation_rad), el_B_hi = std::max(el_B_hi, b.elevation_rad);
    rb.propagate(1.0 / 50.0);
  }
  // Measured in B the elevation sweeps the whole ±90° (the laser crosses the body's poles).
  EXPECT_GT(el_B_hi - el_B_lo, 179.0 * kDeg);
  // In S: L (and z_S) along y_N, across the line of sight −x_N: elevation 0, and z_S a quarter
  // turn from z_N about the line of sight: roll ±90°, both still to 1e-9 rad.
  EXPECT_NEAR(el_lo, 0.0, 1e-9);
  EXPECT_NEAR(el_hi, 0.0, 1e-9);
  EXPECT_NEAR(std::abs(roll_lo), 90.0 * kDeg, 1e-9);
  EXPECT_LT(roll_hi - roll_lo, 1e-9);
}

TEST(SpinFrame, TheBuildersPoseReadsBackAsItsNodeInS) {
  const Seed envisat = seed("envisat");
  forecast::RollModel m = angle_model();
  m.set_spin_frame(envisat.frame);
  const Vec3 laser(-80.0, 0.0, 0.0);
  const Vec3 view_S = Vec3(std::cos(0.3) * std::cos(1.1), std::cos(0.3) * std::sin(1.1), std::sin(0.3));
  const Quat q_BN = envisat.frame.attitude_BN(forecast::pose_for_view(view_S, laser, 0.2));
  const forecast::ViewAngles a = m.angles(q_BN);
  EXPECT_NEAR((a.view_S.normalized() - view_S).norm(), 0.0, 1e-12);
  EXPECT_NEAR(a.elevation_rad, 0.3, 1e-12);
  EXPECT_NEAR(a.roll_rad, 0.2, 1e-12);
  // Once a cell exists the frame is fixed.
  m.cell(0, 0);
  EXPECT_THROW(m.set_spin_frame({}), std::logic_error);
}

TEST(SpinFrame, TheCacheKeyChangesWithTheFrameAndNotForSEqualsB) {
  const Seed zenit = seed("zenit-2-stage");
  mission::ResponseModelOptions in_B, in_S;
  in_S.spin_frame = zenit.frame;
  EXPECT_NE(mission::response_cache_key(zenit.scn, in_B).scenario_hash,
            mission::response_cache_key(zenit.scn, in_S).scenario_hash);
  const Seed dmsp = seed("dmsp-5d2-f11");
  mission::ResponseModelOptions dmsp_S;
  dmsp_S.spin_frame = dmsp.frame;
  EXPECT_EQ(mission::response_cache_key(dmsp.scn, in_B).scenario_hash,
            mission::response_cache_key(dmsp.scn, dmsp_S).scenario_hash);
}
