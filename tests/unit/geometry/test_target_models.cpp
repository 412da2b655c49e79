// The committed target models under meshes/: closed, in their documented frames and sizes.
#include <gtest/gtest.h>

#include "geometry/embree_scene.hpp"
#include "geometry/mass_properties.hpp"
#include "geometry/mesh_loader.hpp"
#include "geometry/mesh_report.hpp"
#include "geometry_test_support.hpp"

namespace despin::geometry {
namespace {

TargetMesh load_model(const std::string& rel) {
  static const physics::MaterialLibrary lib = test::make_test_library();
  return load_target_mesh(test::source_path("meshes/" + rel), lib);
}

TEST(TargetModels, DmspIsClosedAndInItsPrincipalFrame) {
  const TargetMesh m = load_model("dmsp-5d2/dmsp-5d2.obj");
  EXPECT_TRUE(check_closed(m).closed());
  const MassProperties mp = compute_mass_properties(m, 800.0);
  // Written in the principal frame: CoM at the origin, inertia diagonal, z smallest,
  // x middle, y largest (the paper's ordering). Tolerances: float storage in the loader.
  EXPECT_LT(mp.center_of_mass_m.norm(), 1e-5);
  const Mat3& I = mp.inertia_about_com_kgm2;
  const double Imax = I.diagonal().maxCoeff();
  EXPECT_LT(std::abs(I(0, 1)), 1e-6 * Imax);
  EXPECT_LT(std::abs(I(0, 2)), 1e-6 * Imax);
  EXPECT_LT(std::abs(I(1, 2)), 1e-6 * Imax);
  EXPECT_LT(I(2, 2), I(0, 0));
  EXPECT_LT(I(0, 0), I(1, 1));
  // ~6.4 m long along z; the array is 9.29 m² (cells on both faces).
  const physics::MaterialLibrary lib = test::make_test_library();
  const MeshReport r = make_mesh_report(m, lib);
  EXPECT_NEAR(r.bbox_max_m.z() - r.bbox_min_m.z(), 6.4, 1e-5);
  double cells = 0.0, thruster = 0.0, edge = 0.0;
  for (const auto& ma : r.materials) {
    if (ma.name == "solar_cell") cells = ma.area_m2;
    if (ma.name == "thruster") thruster = ma.area_m2;
    if (ma.name == "edge") edge = ma.area_m2;
  }
  EXPECT_NEAR(cells, 2.0 * 9.29, 1e-4);
  EXPECT_GT(thruster, 0.0);
  EXPECT_GT(edge, 0.0);
  EXPECT_GT(r.irradiable_area_m2, 0.5 * (r.total_area_m2 - 2.0 * 9.29));
}

TEST(TargetModels, CubesatIsA3UBoxWithCellsInsideTheRails) {
  const TargetMesh m = load_model("cubesat-3u/cubesat-3u.obj");
  const MassProperties mp = compute_mass_properties(m, 4.0);
  EXPECT_NEAR(mp.volume_m3, 0.1 * 0.1 * 0.3405, 1e-9);
  EXPECT_NEAR(mp.inertia_about_com_kgm2(2, 2), 4.0 / 12 * (0.01 + 0.01), 1e-7);
  EXPECT_NEAR(mp.inertia_about_com_kgm2(0, 0), 4.0 / 12 * (0.01 + 0.3405 * 0.3405), 1e-7);
  const MeshReport r = make_mesh_report(m, test::make_test_library());
  ASSERT_EQ(r.materials.size(), 2u);
  EXPECT_NEAR(r.materials[1].area_m2, 4 * (0.1 - 0.017) * (0.3405 - 0.017), 1e-8);  // cells
  EXPECT_NEAR(r.total_area_m2, 4 * 0.1 * 0.3405 + 2 * 0.01, 1e-8);
}

TEST(TargetModels, AnalyticShapes) {
  const TargetMesh box = load_model("analytic/box.obj");
  const MassProperties mb = compute_mass_properties(box, 6.0);
  EXPECT_NEAR(mb.volume_m3, 6.0, 1e-6 * 6.0);
  EXPECT_NEAR(mb.inertia_about_com_kgm2(0, 0), 6.0 / 12 * (4 + 9), 1e-6 * 6.5);

  const TargetMesh plate = load_model("analytic/plate.obj");
  EXPECT_NEAR(compute_mass_properties(plate, 1.0).volume_m3, 0.002, 1e-9);
  const EmbreeScene scene(plate);
  const RayHit h = scene.intersect(Vec3(-80.0, 0.1, -0.2), Vec3(1, 0, 0));  // laser on −x
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.t_m, 80.0 - 0.001, 1e-5);
  EXPECT_NEAR((plate.face_normal(h.face) - Vec3(-1, 0, 0)).norm(), 0.0, 1e-6);

  const TargetMesh sphere = load_model("analytic/sphere.obj");
  EXPECT_EQ(sphere.triangles.size(), 5120u);
  EXPECT_TRUE(check_closed(sphere).closed());
}

}  // namespace
}  // namespace despin::geometry
