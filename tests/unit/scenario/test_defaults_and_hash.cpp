// Documented defaults (scenario.proto comments, docs/scenario-format.md), conversions that
// the loader owns, and the stability of the resolved text and its hash.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "scenario/fnv_hash.hpp"
#include "scenario_test_util.hpp"

namespace despin::scenario {
namespace {

namespace fs = std::filesystem;

TEST(ScenarioDefaults, MinimalScenarioGetsEveryDocumentedDefault) {
  const LoadedScenario s = load_scenario(test::data("minimal.pbtxt"));
  const Scenario& p = s.proto;
  EXPECT_EQ(p.name(), "minimal");  // file stem
  EXPECT_EQ(p.material_library_path(), fs::path(test::materials_path()).lexically_normal().string());
  EXPECT_EQ(p.target().mesh_path(), fs::path(test::tiny_mesh()).lexically_normal().string());
  EXPECT_EQ(p.target().mesh_scale(), 1.0);
  EXPECT_EQ(s.center_of_mass_B_m, Vec3::Zero());
  EXPECT_TRUE(s.initial_state.q_BN.isApprox(Quat::Identity(), 0.0));
  EXPECT_EQ(s.beam.m2, 1.0);
  EXPECT_EQ(s.beam.rays_per_pulse, 20000);
  EXPECT_EQ(s.laser_position_N_m, Vec3(-80.0, 0.0, 0.0));
  EXPECT_EQ(s.jitter_1.tau_s, 0.1);
  EXPECT_EQ(s.jitter_2.tau_s, 0.1);
  EXPECT_EQ(s.jitter_1.dt_s, 1.0 / 50.0);
  EXPECT_EQ(s.servicer_position.tau_s, 10.0);
  EXPECT_EQ(s.target_position.tau_s, 10.0);
  EXPECT_EQ(s.servicer_position.dt_s, 1.0 / 50.0);
  EXPECT_EQ(p.optimiser().merit_expression(), "1e-3*Lz + 1e5*(Lx^2 + Ly^2)");
  EXPECT_EQ(p.optimiser().map_resolution(), 128);
  EXPECT_EQ(p.optimiser().candidates(), 8);
  EXPECT_EQ(p.optimiser().erosion_jitter_multiple(), 2.0);
  EXPECT_EQ(p.optimiser().lowpass_jitter_multiple(), 1.0);
  EXPECT_EQ(p.run().time_scale(), 1.0);
  EXPECT_EQ(p.run().capture_rate_deg_s(), 4.0);
  EXPECT_EQ(p.run().max_duration_s(), 30.0 * 86400.0);
  EXPECT_EQ(p.run().output_dir(), fs::absolute("out").lexically_normal().string());
  EXPECT_EQ(p.run().mode(), RUN_MODE_INPROC);
  EXPECT_EQ(p.run().pacing(), PACING_LOCKSTEP);
  EXPECT_EQ(p.alarms().transverse_rate_deg_s(), 1.0);
  EXPECT_EQ(p.alarms().deadline_misses(), 10u);
  EXPECT_EQ(p.alarms().silent_heartbeats(), 2.0);
  EXPECT_EQ(p.alarms().recorder_drops(), 0u);
  EXPECT_EQ(p.alarms().omega_rising_deg_s(), 0.01);
}

TEST(ScenarioDefaults, SpinPeriodAndAxisGiveOmega) {
  // Axis (0, 0, 2) is normalised: ω = 2π/T along +z.
  test::TempDir dir;
  const auto path = dir.write(
      "spin.pbtxt",
      test::valid_scenario_text("  inertia_B_kgm2 { ixx: 1 iyy: 1 izz: 1 }\n"
                                "  spin { period_s: 4 axis_B { x: 0 y: 0 z: 2 } }\n"));
  const LoadedScenario s = load_scenario(path);
  EXPECT_NEAR((s.initial_state.omega_BN_B - Vec3(0, 0, 2.0 * M_PI / 4.0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(s.proto.target().spin().axis_b().z(), 1.0);  // normalised in the resolved proto
}

TEST(ScenarioDefaults, EulerZyxMapsBodyIntoInertial) {
  // Yaw 90° about z: x_B points along +y_N (v_N = q_BN v_B).
  test::TempDir dir;
  const auto path = dir.write(
      "euler.pbtxt",
      test::valid_scenario_text(std::string(test::kCubeInertiaAndRate) +
                                "  initial_attitude { euler_zyx_deg { x: 0 y: 0 z: 90 } }\n"));
  const LoadedScenario s = load_scenario(path);
  EXPECT_NEAR((s.initial_state.q_BN * Vec3::UnitX() - Vec3::UnitY()).norm(), 0.0, 1e-15);
  // Roll 90° about x: y_B points along +z_N.
  const Quat roll = quat_from_euler_zyx_deg(0, 0, 90);
  EXPECT_NEAR((roll * Vec3::UnitY() - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  // Applied z-y-x: Rz(90)·Ry(90)·z_B = Rz(90)·x = +y_N.
  const Quat zy = quat_from_euler_zyx_deg(90, 90, 0);
  EXPECT_NEAR((zy * Vec3::UnitZ() - Vec3::UnitY()).norm(), 0.0, 1e-15);
}

TEST(ScenarioDefaults, QuaternionNormalisedWithinTolerance) {
  test::TempDir dir;
  const auto path = dir.write(
      "q.pbtxt", test::valid_scenario_text(std::string(test::kCubeInertiaAndRate) +
                                           "  initial_attitude { q_BN { w: 1.0000005 } }\n"));
  const LoadedScenario s = load_scenario(path);
  EXPECT_NEAR(s.initial_state.q_BN.norm(), 1.0, 1e-15);
  EXPECT_NEAR(s.proto.target().initial_attitude().q_bn().w(), 1.0, 1e-15);
}

TEST(ScenarioDefaults, InertiaFromMeshLeavesTensorZero) {
  test::TempDir dir;
  const auto path = dir.write(
      "mesh_inertia.pbtxt",
      test::valid_scenario_text("  inertia_from_mesh: true\n  omega_BN_B_rad_s { z: 0.5 }\n"));
  const LoadedScenario s = load_scenario(path);
  EXPECT_TRUE(s.inertia_from_mesh);
  EXPECT_EQ(s.inertia_B_kgm2, Mat3::Zero());
}

TEST(ScenarioDefaults, JitterSigmaConvertedFromMicroradians) {
  const LoadedScenario s = test::load_reference(
      {{"jitter.angle_1.sigma_urad", "40"}, {"jitter.angle_2.tau_s", "0.5"},
       {"servicer_position.sigma_m", "0.01"}, {"jitter.time_step_s", "0.001"}});
  EXPECT_DOUBLE_EQ(s.jitter_1.sigma, 40e-6);
  EXPECT_EQ(s.jitter_2.tau_s, 0.5);
  EXPECT_EQ(s.servicer_position.sigma, 0.01);
  EXPECT_EQ(s.jitter_1.dt_s, 0.001);
  EXPECT_EQ(s.target_position.dt_s, 0.001);
}

TEST(ScenarioHash, Fnv1aKnownVectors) {
  // Published FNV-1a 64 test vectors.
  EXPECT_EQ(fnv1a_64_hex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a_64_hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(fnv1a_64_hex("foobar"), "85944171f73967e8");
}

TEST(ScenarioHash, StableAndSensitive) {
  const LoadedScenario a = test::load_reference();
  const LoadedScenario b = test::load_reference();
  EXPECT_EQ(a.hash.size(), 16u);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.hash, fnv1a_64_hex(resolved_text(a)));
  const LoadedScenario c = test::load_reference({{"run.seed", "2"}});
  EXPECT_NE(a.hash, c.hash);
}

TEST(ScenarioHash, ResolvedTextIsAFixedPoint) {
  // The resolved text is itself a complete scenario: loading it changes nothing, bit for bit,
  // also for a quaternion and spin axis that needed normalising.
  const LoadedScenario a = test::load_reference({{"target.initial_attitude.q_BN.w", "0.8"},
                                                 {"target.initial_attitude.q_BN.x", "0.6"},
                                                 {"target.initial_attitude.q_BN.z", "3e-7"},
                                                 {"target.spin.axis_B.x", "1"},
                                                 {"target.spin.axis_B.y", "2"},
                                                 {"target.spin.axis_B.z", "3"}});
  EXPECT_NE(a.proto.target().initial_attitude().q_bn().w(), 0.8);  // it was normalised
  test::TempDir dir;
  const auto path = dir.write("resolved.pbtxt", resolved_text(a));
  const LoadedScenario b = load_scenario(path);
  EXPECT_EQ(resolved_text(b), resolved_text(a));
  EXPECT_EQ(b.hash, a.hash);
  EXPECT_EQ(b.initial_state.omega_BN_B, a.initial_state.omega_BN_B);
  EXPECT_EQ(b.initial_state.q_BN.coeffs(), a.initial_state.q_BN.coeffs());
  EXPECT_EQ(b.beam.waist_radius_m, a.beam.waist_radius_m);
  EXPECT_EQ(b.jitter_1.dt_s, a.jitter_1.dt_s);
}

}  // namespace
}  // namespace despin::scenario
