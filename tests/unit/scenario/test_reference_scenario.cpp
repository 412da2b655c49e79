// The committed reference scenario (paper §5, docs/physics.md) loads to the paper's numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenario_test_util.hpp"

namespace despin::scenario {
namespace {

using test::load_reference;

TEST(ScenarioReference, SpinGivesPaperAngularMomentum) {
  const LoadedScenario s = load_reference();
  // L = I ω with I_zz = 460 kg m², ω = 2π / 7.6 s about +z_B: 380.3 kg m²/s (paper §5).
  const Vec3 L_B = s.inertia_B_kgm2 * s.initial_state.omega_BN_B;
  EXPECT_NEAR(L_B.z(), 380.3, 0.1);
  EXPECT_NEAR(L_B.z(), 460.0 * 2.0 * M_PI / 7.6, 1e-9);
  EXPECT_EQ(L_B.x(), 0.0);
  EXPECT_EQ(L_B.y(), 0.0);
  EXPECT_FALSE(s.inertia_from_mesh);
  EXPECT_EQ(s.inertia_B_kgm2, Vec3(1500, 1700, 460).asDiagonal().toDenseMatrix());
  EXPECT_EQ(s.mass_kg, 800.0);
  EXPECT_TRUE(s.initial_state.q_BN.isApprox(Quat::Identity(), 0.0));
}

TEST(ScenarioReference, LaserConvertedToSi) {
  const LoadedScenario s = load_reference();
  EXPECT_EQ(s.rep_rate_hz, 50.0);
  EXPECT_EQ(s.efficiency_total, 0.2);
  // Conversions divide by exact powers of ten: equal to the SI literals within round-off.
  EXPECT_DOUBLE_EQ(s.beam.wavelength_m, 1064e-9);
  EXPECT_DOUBLE_EQ(s.beam.pulse_energy_J, 0.42);
  EXPECT_DOUBLE_EQ(s.beam.pulse_length_s, 8e-9);
  EXPECT_DOUBLE_EQ(s.beam.waist_radius_m, 1.43e-3);
  EXPECT_DOUBLE_EQ(s.beam.focus_distance_m, 80.0);
  EXPECT_DOUBLE_EQ(s.beam.aperture_radius_m, 0.1);
  EXPECT_EQ(s.beam.m2, 1.0);
  EXPECT_EQ(s.beam.profile, physics::ProfileKind::kGaussian);
  EXPECT_EQ(s.beam.rays_per_pulse, 20000);
  EXPECT_EQ(s.laser_position_N_m, Vec3(-80.0, 0.0, 0.0));
}

TEST(ScenarioReference, NominalPointingFom2OneRevolution) {
  const LoadedScenario s = load_reference();
  for (const auto* ou : {&s.jitter_1, &s.jitter_2, &s.servicer_position, &s.target_position})
    EXPECT_EQ(ou->sigma, 0.0);
  EXPECT_DOUBLE_EQ(s.jitter_1.dt_s, 1.0 / 50.0);  // default time step = 1 / rep rate
  EXPECT_EQ(s.proto.optimiser().merit_expression(), "1e-3*Lz + 1e5*(Lx^2 + Ly^2)");
  EXPECT_EQ(s.proto.run().revolutions(), 1.0);
  EXPECT_EQ(s.proto.run().seed(), 1u);
  EXPECT_EQ(s.proto.target().default_material(), "aluminium");
  // One revolution at 50 Hz is 380 pulses (paper §5.2).
  EXPECT_NEAR(s.proto.run().revolutions() * s.proto.target().spin().period_s() * s.rep_rate_hz,
              380.0, 1e-9);
  EXPECT_TRUE(s.materials.contains("aluminium"));
  EXPECT_EQ(s.materials.size(), 6);
}

TEST(ScenarioReference, LoadsAsCommittedWhenTheMeshExists) {
  const std::string mesh = test::source("meshes/dmsp-5d2/dmsp-5d2.obj");
  if (!std::filesystem::exists(mesh)) GTEST_SKIP() << "mesh not generated yet: " << mesh;
  const LoadedScenario s = load_scenario(test::reference_path());
  EXPECT_EQ(s.proto.target().mesh_path(), std::filesystem::path(mesh).lexically_normal().string());
  // Every material the mesh uses resolves in the library by name (no material_map needed).
  std::ifstream obj(mesh);
  std::string line;
  int used = 0;
  while (std::getline(obj, line)) {
    if (line.rfind("usemtl ", 0) != 0) continue;
    const std::string name = line.substr(7, line.find_last_not_of(" \r") - 6);
    EXPECT_TRUE(s.materials.contains(name)) << "mesh material '" << name << "'";
    ++used;
  }
  EXPECT_GE(used, 1);
}

}  // namespace
}  // namespace despin::scenario
