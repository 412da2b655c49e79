// Loading in every supported format, and one precise message per kind of bad file.
#include <gtest/gtest.h>

#include <string>

#include "geometry/mass_properties.hpp"
#include "geometry/mesh_loader.hpp"
#include "geometry_test_support.hpp"

namespace despin::geometry {
namespace {

using test::make_test_library;
using test::source_path;

std::string data(const std::string& name) { return source_path("tests/data/meshes/" + name); }

// Loads and expects a std::runtime_error whose message contains every fragment.
void expect_refused(const std::string& file, const std::vector<std::string>& fragments,
                    const MeshLoadOptions& opt = {}) {
  const physics::MaterialLibrary lib = make_test_library();
  try {
    load_target_mesh(file, lib, opt);
    ADD_FAILURE() << file << " was accepted";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    for (const std::string& f : fragments)
      EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' missing from: " << msg;
  }
}

class TetraFormat : public ::testing::TestWithParam<std::string> {};

TEST_P(TetraFormat, LoadsClosedTetrahedronOfVolumeOneSixth) {
  const physics::MaterialLibrary lib = make_test_library();
  MeshLoadOptions opt;
  opt.default_material = "aluminium";  // STL and PLY carry no material names
  const TargetMesh mesh = load_target_mesh(data(GetParam()), lib, opt);
  ASSERT_EQ(mesh.triangles.size(), 4u);
  EXPECT_EQ(mesh.vertices_m.size(), 4u);  // welded: STL repeats vertices per facet
  EXPECT_TRUE(check_closed(mesh).closed());
  const MassProperties mp = compute_mass_properties(mesh, 1.0);
  EXPECT_NEAR(mp.volume_m3, 1.0 / 6.0, 1e-7);  // float storage in the loader: ~1e-7
  EXPECT_NEAR((mp.center_of_mass_m - Vec3(0.25, 0.25, 0.25)).norm(), 0.0, 1e-7);
  for (int f : mesh.face_material) EXPECT_EQ(mesh.material_names.at(f), "aluminium");
  EXPECT_EQ(mesh.material_names.size(), static_cast<size_t>(lib.size()));
}

INSTANTIATE_TEST_SUITE_P(AllFormats, TetraFormat,
                         ::testing::Values("tetra.obj", "tetra.stl", "tetra.ply", "tetra.gltf"),
                         [](const auto& info) {
                           std::string n = info.param;
                           return n.substr(n.find('.') + 1);
                         });

TEST(MeshLoader, ScaleAndMaterialMapApply) {
  const physics::MaterialLibrary lib = make_test_library();
  MeshLoadOptions opt;
  opt.scale = 1e-3;  // file in mm
  opt.material_map = {{"aluminium", "mli_kapton"}};
  // All faces become mli_kapton (not irradiable): the map applies, so the file is refused.
  EXPECT_THROW(load_target_mesh(data("tetra.obj"), lib, opt), std::runtime_error);
  opt.material_map = {{"aluminium", "aluminium_tabulated"}};
  const TargetMesh mesh = load_target_mesh(data("tetra.obj"), lib, opt);
  EXPECT_NEAR(compute_mass_properties(mesh, 1.0).volume_m3, 1e-9 / 6.0, 1e-16);
  for (int f : mesh.face_material) EXPECT_EQ(mesh.material_names.at(f), "aluminium_tabulated");
}

TEST(MeshLoader, WindingIsKept) {
  const physics::MaterialLibrary lib = make_test_library();
  const TargetMesh mesh = load_target_mesh(data("tetra.obj"), lib);
  // Face 1 3 2 of the file lies in z = 0 and must face −z.
  EXPECT_NEAR((mesh.face_normal(0) - Vec3(0, 0, -1)).norm(), 0.0, 1e-7);
}

TEST(MeshLoader, MissingFile) { expect_refused(data("no_such_file.obj"), {"no_such_file.obj", "not found"}); }

TEST(MeshLoader, EmptyFile) { expect_refused(data("empty.obj"), {"empty.obj", "empty"}); }

TEST(MeshLoader, UnparseableFileCarriesAssimpsReason) {
  expect_refused(data("garbage.gltf"), {"garbage.gltf", "cannot parse: "});
}

TEST(MeshLoader, GltfIsNeverReadAsAnotherFormat) {
  // OBJ text in a .gltf file: assimp 5.2 used to guess OBJ from the content and load it. The
  // glTF check (gltf_check.hpp) now refuses it before assimp sees it.
  expect_refused(data("obj_text_named.gltf"),
                 {"obj_text_named.gltf", "cannot parse: not glTF JSON: parse error at line 1, "
                                         "column 1: syntax error while parsing value"});
}

TEST(MeshLoader, NonFiniteVertexIsNamed) {
  expect_refused(data("nan_vertex.obj"), {"nan_vertex.obj", "vertex", "not finite", "nan"});
}

TEST(MeshLoader, DegenerateTriangleIsCountedAndRefused) {
  // assimp must not drop it before we see it (we do not ask for FindDegenerates).
  expect_refused(data("degenerate_triangle.obj"),
                 {"degenerate_triangle.obj", "1 degenerate triangle", "area 0"});
  // With a tolerance below zero nothing counts as degenerate: the file then loads.
  MeshLoadOptions opt;
  opt.degenerate_area_tolerance_m2 = -1.0;
  const physics::MaterialLibrary lib = make_test_library();
  EXPECT_EQ(load_target_mesh(data("degenerate_triangle.obj"), lib, opt).triangles.size(), 5u);
}

TEST(MeshLoader, TriangleRepeatingAVertexIsDegenerate) {
  expect_refused(data("degenerate_repeated_vertex.obj"), {"1 degenerate triangle", "area 0"});
}

TEST(MeshLoader, NodeTransformIsAppliedAndMirroringKeepsOutwardWinding) {
  // glTF node: x mirrored, translated by (2, 3, 4). A mirror flips the winding; the loader
  // must flip it back, so the volume stays +1/6 and the CoM lands at (2−¼, 3+¼, 4+¼).
  const physics::MaterialLibrary lib = make_test_library();
  const TargetMesh mesh = load_target_mesh(data("tetra_mirrored_node.gltf"), lib);
  const MassProperties mp = compute_mass_properties(mesh, 1.0);
  EXPECT_NEAR(mp.volume_m3, 1.0 / 6.0, 1e-7);
  EXPECT_NEAR((mp.center_of_mass_m - Vec3(1.75, 3.25, 4.25)).norm(), 0.0, 1e-6);
}

TEST(MeshLoader, DegenerateToleranceIsAnAreaThreshold) {
  // The tetrahedron's smallest face has area 0.5 m²: a threshold above that refuses all 4.
  MeshLoadOptions opt;
  opt.degenerate_area_tolerance_m2 = 0.6;
  expect_refused(data("tetra.obj"), {"3 degenerate triangles"}, opt);
}

TEST(MeshLoader, UnknownMaterialNamesMeshMaterialAndKnownNames) {
  expect_refused(data("unknown_material.obj"),
                 {"unknown_material.obj", "'unobtainium'", "aluminium, solar_cell, thruster, edge"});
}

TEST(MeshLoader, NoIrradiableFace) {
  expect_refused(data("no_irradiable.obj"), {"no_irradiable.obj", "no irradiable face", "solar_cell"});
}

TEST(MeshLoader, MissingDefaultMaterialIsReported) {
  expect_refused(data("tetra.stl"), {"tetra.stl", "default_material"});
}

}  // namespace
}  // namespace despin::geometry
