// The target catalogue (docs/targets.md): every model loads and is closed, every scenario validates,
// and Envisat's full inertia tensor reaches the dynamics.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/mesh_loader.hpp"
#include "mission/cores/core_configs.hpp"
#include "mission/cores/target_model.hpp"
#include "mission/cores/twin_core.hpp"

using namespace despin;

namespace {

const std::string kDir = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/";
const std::vector<std::string> kCatalogue = {"dmsp-5d2-f11", "envisat", "topex-poseidon",
                                             "zenit-2-stage", "cubesat-3u"};

}  // namespace

TEST(Catalogue, EveryScenarioValidatesAndItsMeshLoadsClosed) {
  for (const auto& name : kCatalogue) {
    SCOPED_TRACE(name);
    const scenario::LoadedScenario scn = scenario::load_scenario(kDir + name + ".pbtxt");
    EXPECT_EQ(scn.proto.target().name(), name);
    const mission::TargetModel model(scn);
    ASSERT_TRUE(model.mesh_mass_properties().has_value()) << "mesh not closed";
    const auto& mp = *model.mesh_mass_properties();
    EXPECT_GT(mp.volume_m3, 0.0);  // outward winding (inside-out gives a negative volume)
    EXPECT_DOUBLE_EQ(mp.mass_kg, scn.mass_kg);
    // Every face material is in the library and at least one face can be aimed at.
    bool irradiable = false;
    for (int m : model.mesh().face_material) irradiable |= scn.materials.by_index(m).irradiable;
    EXPECT_TRUE(irradiable);
    // The body-frame origin is the mesh's centre of mass (to 1 mm).
    const auto centred = geometry::compute_mass_properties(model.mesh(), scn.mass_kg);
    EXPECT_LT(centred.center_of_mass_m.norm(), 1e-3);
  }
}

TEST(Catalogue, MeshMassPropertiesMatchClosedFormsWhereTheShapeIsSimple) {
  // The CubeSat is a 0.1 × 0.1 × 0.3405 m box of 4 kg: I = m (a² + b²)/12.
  const auto scn = scenario::load_scenario(kDir + "cubesat-3u.pbtxt");
  const mission::TargetModel model(scn);
  const Mat3& I = model.inertia_B_kgm2();  // inertia_from_mesh
  EXPECT_NEAR(I(0, 0), 4.0 * (0.01 + 0.3405 * 0.3405) / 12.0, 1e-9);
  EXPECT_NEAR(I(2, 2), 4.0 * 0.02 / 12.0, 1e-9);
  EXPECT_NEAR(I(0, 1), 0.0, 1e-12);
}

TEST(Catalogue, EnvisatUsesTheFullPublishedTensor) {
  const auto scn = scenario::load_scenario(kDir + "envisat.pbtxt");
  const mission::TargetModel model(scn);
  const Mat3& I = model.inertia_B_kgm2();
  EXPECT_DOUBLE_EQ(I(0, 0), 17023.3);
  EXPECT_DOUBLE_EQ(I(0, 1), 397.1);
  EXPECT_DOUBLE_EQ(I(1, 0), 397.1);
  EXPECT_DOUBLE_EQ(I(0, 2), -2171.4);
  EXPECT_DOUBLE_EQ(I(1, 2), 344.2);
  EXPECT_DOUBLE_EQ(I(2, 2), 129112.2);
  // 134.74 s about z_B: ω = 2π/134.74 rad/s, L_B = I ω ẑ (off-diagonal terms tilt L from ω).
  const Vec3 w = scn.initial_state.omega_BN_B;
  EXPECT_NEAR(w.norm(), 2.0 * M_PI / 134.74, 1e-12);
}

TEST(Catalogue, EnvisatOffDiagonalTermsChangeTheDynamics) {
  const auto scn = scenario::load_scenario(kDir + "envisat.pbtxt");
  const mission::TargetModel model(scn);
  mission::TwinConfig full = mission::twin_config(scn, model);
  mission::TwinConfig diag = full;
  diag.inertia_B_kgm2 = Mat3(full.inertia_B_kgm2.diagonal().asDiagonal());
  mission::TwinCore a(full), b(diag);
  const Vec3 w0 = a.state().omega_BN_B_rad_s;
  const int pulses = static_cast<int>(std::lround(134.74 * 50.0));  // one spin period
  double dev_full = 0.0, dev_diag = 0.0;
  for (int k = 0; k < pulses; ++k) {
    a.step(Vec3::Zero());
    b.step(Vec3::Zero());
    dev_full = std::max(dev_full, (a.state().omega_BN_B_rad_s - w0).norm());
    dev_diag = std::max(dev_diag, (b.state().omega_BN_B_rad_s - w0).norm());
  }
  // Diagonal tensor: ω along the principal z axis is a steady spin, ω_B stays put.
  EXPECT_LT(dev_diag, 1e-12 * w0.norm());
  // Full tensor: z_B is not principal (L_B tilts 17 mrad from ω), ω_B wobbles by percents.
  EXPECT_GT(dev_full, 1e-2 * w0.norm());
  // Both conserve |L| torque-free (docs/physics.md).
  EXPECT_NEAR(a.state().L_N_kgm2_s.norm() / (full.inertia_B_kgm2 * w0).norm(), 1.0, 1e-9);
}
