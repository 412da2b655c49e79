// The inspect-mesh report: areas and mass figures that follow from the shape.
#include <gtest/gtest.h>

#include "geometry/mesh_report.hpp"
#include "geometry_test_support.hpp"

namespace despin::geometry {
namespace {

TEST(MeshReport, BoxAreasPerMaterialAndMass) {
  const physics::MaterialLibrary lib = test::make_test_library();
  TargetMesh box = test::make_box(1.0, 2.0, 3.0, lib.index_of("aluminium"));
  box.material_names = lib.names();
  // The two +z/−z triangles pairs: faces 2,3 are +z (1 × 2 m²); make them solar cells.
  box.face_material[2] = box.face_material[3] = lib.index_of("solar_cell");
  const MeshReport r = make_mesh_report(box, lib, 60.0);
  EXPECT_EQ(r.triangle_count, 12);
  EXPECT_EQ(r.vertex_count, 8);
  EXPECT_NEAR(r.total_area_m2, 2 * (1 * 2 + 2 * 3 + 1 * 3), 1e-12);
  EXPECT_NEAR(r.irradiable_area_m2, 22.0 - 2.0, 1e-12);
  ASSERT_EQ(r.materials.size(), 2u);
  EXPECT_EQ(r.materials[1].name, "solar_cell");
  EXPECT_EQ(r.materials[1].face_count, 2);
  EXPECT_NEAR(r.materials[1].area_m2, 2.0, 1e-12);
  EXPECT_NEAR((r.bbox_max_m - Vec3(0.5, 1.0, 1.5)).norm(), 0.0, 1e-12);
  ASSERT_TRUE(r.mass.has_value());
  EXPECT_NEAR(r.mass->inertia_about_com_kgm2(2, 2), 60.0 / 12 * (1 + 4), 1e-9);

  const nlohmann::json j = mesh_report_json(r);
  EXPECT_EQ(j["triangle_count"], 12);
  EXPECT_TRUE(j["closed"].get<bool>());
  EXPECT_NEAR(j["mass_properties"]["volume_m3"].get<double>(), 6.0, 1e-12);
  EXPECT_NEAR(j["irradiable_area_m2"].get<double>(), 20.0, 1e-12);
  const std::string text = format_mesh_report_text(r);
  EXPECT_NE(text.find("solar_cell"), std::string::npos);
  EXPECT_NE(text.find("closed: yes"), std::string::npos);
}

TEST(MeshReport, OpenMeshHasNoMassButSaysWhy) {
  const physics::MaterialLibrary lib = test::make_test_library();
  TargetMesh box = test::make_box(1.0, 1.0, 1.0);
  box.triangles.pop_back();
  box.face_material.pop_back();
  const MeshReport r = make_mesh_report(box, lib, 1.0);
  EXPECT_FALSE(r.closedness.closed());
  EXPECT_FALSE(r.mass.has_value());
  EXPECT_NE(r.mass_error.find("not closed"), std::string::npos);
  EXPECT_EQ(mesh_report_json(r)["open_edge_count"], 3);
}

}  // namespace
}  // namespace despin::geometry
