// Issue 14: despin reads OBJ itself (common/geometry/obj_reader.cpp) instead of through
// assimp's OBJ importer. The proof that nothing changed: on every OBJ file in the repository
// (the shipped targets in meshes/ and the test meshes) both readers give the same target
// bit for bit (vertices, triangles, face materials), or both refuse the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "geometry/mesh_loader.hpp"
#include "geometry_test_support.hpp"

namespace despin::geometry {
namespace {

using test::make_test_library;
using test::source_path;

std::vector<std::string> repository_obj_files() {
  std::vector<std::string> files;
  for (const char* dir : {"meshes", "tests/data/meshes", "tests/data/scenarios"})
    for (const auto& e : std::filesystem::recursive_directory_iterator(source_path(dir)))
      if (e.path().extension() == ".obj") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

struct Outcome {
  bool loaded = false;
  TargetMesh mesh;
  std::string error;
};

Outcome build(const std::string& path, bool with_assimp) {
  MeshLoadOptions opt;
  opt.default_material = "aluminium";
  Outcome o;
  try {
    const std::string who = "mesh '" + path + "'";
    o.mesh = build_target_mesh(with_assimp ? read_with_assimp(path, who) : read_obj(path, who), path,
                               make_test_library(), opt);
    o.loaded = true;
  } catch (const std::runtime_error& e) {
    o.error = e.what();
  }
  return o;
}

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

TEST(ObjReader, EveryRepositoryObjLoadsExactlyAsAssimpLoadedIt) {
  const std::vector<std::string> files = repository_obj_files();
  ASSERT_GE(files.size(), 17u);  // 8 shipped targets, 8 test meshes, 1 scenario mesh
  size_t shipped_loaded = 0;
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    if (std::filesystem::file_size(f) == 0) continue;  // empty.obj: refused before any reader
    const Outcome a = build(f, true);
    const Outcome d = build(f, false);
    ASSERT_EQ(a.loaded, d.loaded) << "assimp: " << a.error << "\ndespin: " << d.error;
    if (!a.loaded) continue;
    shipped_loaded += f.find("/meshes/") != std::string::npos && f.find("tests/") == std::string::npos;
    ASSERT_EQ(a.mesh.vertices_m.size(), d.mesh.vertices_m.size());
    for (size_t v = 0; v < a.mesh.vertices_m.size(); ++v)
      ASSERT_TRUE(same_bits(a.mesh.vertices_m[v], d.mesh.vertices_m[v])) << "vertex " << v;
    ASSERT_EQ(a.mesh.triangles, d.mesh.triangles);
    ASSERT_EQ(a.mesh.face_material, d.mesh.face_material);
  }
  EXPECT_EQ(shipped_loaded, 8u);
}

class ObjFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("despin_obj_reader_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // The message for `text` as an .obj file, without "mesh '<path>': ".
  std::string refusal(const std::string& text) {
    const std::string p = (dir_ / "t.obj").string();
    std::ofstream(p, std::ios::binary) << text;
    MeshLoadOptions opt;
    opt.default_material = "aluminium";
    try {
      load_target_mesh(p, make_test_library(), opt);
      ADD_FAILURE() << "accepted";
    } catch (const std::runtime_error& e) {
      const std::string w = e.what(), prefix = "mesh '" + p + "': ";
      return w.rfind(prefix, 0) == 0 ? w.substr(prefix.size()) : w;
    }
    return "";
  }
  std::filesystem::path dir_;
};

const std::string kTetra = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\n";

// What assimp skipped or read as something else is refused, naming the line.
TEST_F(ObjFiles, LinesAssimpSkippedAreRefused) {
  EXPECT_EQ(refusal("v 0 0 0 0 0\n" + kTetra + "f 2 3 4\n"),
            "OBJ line 1: v with 5 values; allowed 3 (x y z), 4 (x y z w) or 6 (x y z r g b)");
  EXPECT_EQ(refusal("v 0 0 zero\n"), "OBJ line 1: 'zero' is not a number");
  EXPECT_EQ(refusal(kTetra + "f 2 3 5\n"), "OBJ line 8: vertex reference 5 past the last vertex; allowed [1, 4]");
  EXPECT_EQ(refusal(kTetra + "f 2 3 -5\n"),
            "OBJ line 8: vertex reference -5 before the first vertex; allowed [-4, -1] here");
  EXPECT_EQ(refusal(kTetra + "f 2 3 0\n"), "OBJ line 8: vertex reference '0' is not a non-zero integer");
  EXPECT_EQ(refusal(kTetra + "f 2 3\n"), "OBJ line 8: f with 2 vertices; allowed at least 3");
  EXPECT_EQ(refusal(kTetra + "curv 0 1 2\n"),
            "OBJ line 8: unknown statement 'curv' (allowed: v, vt, vn, vp, f, l, p, o, g, s, usemtl, "
            "mtllib, # comments)");
  EXPECT_EQ(refusal("v 0 0 0\nv 1\x01 0 0\n"),
            "OBJ line 2: control byte 0x01 (an OBJ line is text separated by spaces or tabs)");
  EXPECT_EQ(refusal("v 0 0 0 0\n"), "OBJ line 1: v with w = 0 (homogeneous coordinates divide by w)");
  EXPECT_EQ(refusal("v 0 0 0\nv 2 0 0\nv 1 0.2 0\nv 2 2 0\nv 0 2 0\nf 1 2 3 4 5\n"),
            "OBJ line 6: a face of 5 vertices that is not convex (split it into triangles)");
}

// Relative references, i/t/n references, quads (split 0-1-2, 0-2-3 as assimp split convex
// quads) and a trailing comment load.
TEST_F(ObjFiles, ValidStatementsLoad) {
  const std::string p = (dir_ / "cube.obj").string();
  std::ofstream(p) << "# cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                      "vt 0 0\nvn 0 0 1\ns off\ng box\nusemtl aluminium\n"
                      "f 1/1/1 4/1/1 3/1/1 2/1/1\nf 5//1 6//1 7//1 8//1 # top\n"
                      "f -8 -7 -3 -4\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  MeshLoadOptions opt;
  const TargetMesh m = load_target_mesh(p, make_test_library(), opt);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_EQ(m.vertices_m.size(), 8u);
  EXPECT_EQ(m.triangles[0], Eigen::Vector3i(0, 1, 2));  // 1 4 3: the fan from the first vertex
  EXPECT_EQ(m.triangles[1], Eigen::Vector3i(0, 2, 3));
}

}  // namespace
}  // namespace despin::geometry
