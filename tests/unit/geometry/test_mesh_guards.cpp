// Issue 14: malformed meshes are refused with one clear message before they can hang or abort
// assimp (PLY), faces assimp would drop (glTF indices) and wrong winding are refused.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "geometry/mesh_loader.hpp"
#include "geometry/mesh_winding.hpp"
#include "geometry/ply_header_check.hpp"
#include "geometry_test_support.hpp"

namespace despin::geometry {
namespace {

using test::make_test_library;
using test::source_path;

std::string data(const std::string& name) { return source_path("tests/data/meshes/" + name); }

class PlyFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("despin_mesh_guard_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  // The message load_target_mesh throws (fails the test when it accepts the file).
  std::string refusal(const std::string& path) {
    MeshLoadOptions opt;
    opt.default_material = "aluminium";
    const auto t0 = std::chrono::steady_clock::now();
    try {
      load_target_mesh(path, make_test_library(), opt);
      ADD_FAILURE() << path << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
      return e.what();
    }
    return "";
  }
  std::filesystem::path dir_;
};

const std::string kHeader =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
const std::string kVertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const std::string kFaces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

// The tetrahedron as binary little-endian PLY (uchar count, int indices).
std::string binary_tetra() {
  std::string b =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nelement face 4\n"
      "property list uchar int vertex_indices\nend_header\n";
  const float v[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  b.append(reinterpret_cast<const char*>(v), sizeof v);
  const int32_t f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& face : f) {
    b.push_back(3);
    b.append(reinterpret_cast<const char*>(face), sizeof face);
  }
  return b;
}

TEST_F(PlyFiles, WellFormedAsciiAndBinaryLoad) {
  MeshLoadOptions opt;
  opt.default_material = "aluminium";
  EXPECT_EQ(load_target_mesh(write("a.ply", kHeader + kVertices + kFaces), make_test_library(), opt)
                .triangles.size(), 4u);
  EXPECT_EQ(load_target_mesh(write("b.ply", binary_tetra()), make_test_library(), opt)
                .triangles.size(), 4u);
}

TEST_F(PlyFiles, HeaderProblemsNamedWithTheirLine) {
  const std::string p1 = write("noend.ply", "ply\nformat ascii 1.0\nelement vertex 4\n");
  EXPECT_EQ(refusal(p1), "mesh '" + p1 + "': PLY header: no end_header line (truncated file?)");
  const std::string huge =
      "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nend_header\n";
  const std::string p2 = write("huge.ply", huge);
  EXPECT_EQ(refusal(p2), "mesh '" + p2 + "': PLY header line 3: element vertex claims 99999999999 "
                                         "items in a file of " + std::to_string(huge.size()) + " bytes");
  const std::string p3 = write("order.ply", "ply\nproperty float x\nformat ascii 1.0\nend_header\n");
  EXPECT_EQ(refusal(p3), "mesh '" + p3 + "': PLY header line 2: 'property' before the format line");
  const std::string p4 = write("kw.ply", "ply\nformat ascii 1.0\nelemnt vertex 4\nend_header\n");
  EXPECT_EQ(refusal(p4), "mesh '" + p4 + "': PLY header line 3: unknown keyword 'elemnt'");
  const std::string p5 = write("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"
                                           "property list float int x\nend_header\n");
  EXPECT_EQ(refusal(p5), "mesh '" + p5 + "': PLY header line 4: list count type 'float' must be an "
                                         "integer type");
  const std::string p6 = write("noface.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"
                                             "property float x\nproperty float y\n"
                                             "property float z\nend_header\n0 0 0\n");
  EXPECT_EQ(refusal(p6), "mesh '" + p6 + "': PLY header: needs a vertex and a face element");
}

TEST_F(PlyFiles, TruncatedBodiesRefusedBeforeAssimp) {
  const std::string bin = binary_tetra();
  const std::string p1 = write("cut.ply", bin.substr(0, bin.size() - 5));
  EXPECT_EQ(refusal(p1), "mesh '" + p1 + "': PLY element face 3: ends past the end of the file (" +
                             std::to_string(bin.size() - 5) + " bytes; truncated?)");
  const std::string p2 = write("cut_ascii.ply", kHeader + kVertices + "3 0 2 1\n3 0 1");
  EXPECT_EQ(refusal(p2), "mesh '" + p2 + "': PLY element face 1: the file ends before this item "
                                         "(truncated?)");
}

TEST_F(PlyFiles, FaceIndicesCheckedAgainstTheVertexCount) {
  const std::string p1 = write("idx.ply", kHeader + kVertices + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 9\n");
  EXPECT_EQ(refusal(p1), "mesh '" + p1 + "': PLY element face 3: vertex index 9 out of range [0, 4)");
  std::string bin = binary_tetra();
  bin[bin.size() - 13] = 1;  // face 3's count (1 byte before its 3 ints): 3 → 1
  const std::string p2 = write("count.ply", bin);
  EXPECT_EQ(refusal(p2), "mesh '" + p2 + "': PLY element face 3: 1 vertex indices; allowed [3, 1024]");
  const std::string p3 = write("neg.ply", kHeader + kVertices + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 -1\n");
  EXPECT_EQ(refusal(p3), "mesh '" + p3 + "': PLY element face 3: vertex index -1 out of range [0, 4)");
}

// Found by fuzz/fuzz_mesh_ply: a binary body starting with a newline, which assimp skips, so
// it read the data one byte late and aborted (ai_assert in TriangulateProcess).
TEST_F(PlyFiles, BinaryBodyAssimpWouldMisreadIsRefused) {
  const std::string p = data("fuzz_ply_shifted_body.ply");
  EXPECT_EQ(refusal(p), "mesh '" + p + "': PLY body: starts with a whitespace byte after "
                        "end_header, which assimp would skip (misreading the binary data)");
  const std::string extra = write("extra.ply", binary_tetra() + "xyz");
  EXPECT_EQ(refusal(extra), "mesh '" + extra + "': PLY body: 3 bytes after the last element (a "
                            "binary body must end where its elements end)");
}

// Found by fuzz/fuzz_mesh_ply: assimp stopped reading at the NUL and aborted on the cut faces.
TEST_F(PlyFiles, AsciiBodyWithNulRefused) {
  const std::string p = data("fuzz_ply_ascii_nul.ply");
  EXPECT_EQ(refusal(p), "mesh '" + p + "': PLY body: NUL byte at offset 214 (an ASCII body is text)");
}

// Found by fuzz/fuzz_mesh_ply: form feeds inside "property float y" split the line for our
// check but not for assimp, which then read another layout and crashed (SEGV).
TEST_F(PlyFiles, ControlBytesInTextRefused) {
  const std::string p = data("fuzz_ply_form_feed_header.ply");
  EXPECT_EQ(refusal(p), "mesh '" + p + "': PLY header line 5: control byte 0x0c (a PLY header "
                        "is text separated by spaces or tabs)");
  const std::string body = write("vt.ply", kHeader + "0 0 0\n1\v0 0\n0 1 0\n0 0 1\n" + kFaces);
  EXPECT_EQ(refusal(body), "mesh '" + body + "': PLY body: control byte 0x0b at offset " +
                               std::to_string(kHeader.size() + 7) + " (an ASCII body is numbers "
                               "separated by spaces, tabs and line ends)");
}

// Found by fuzz/fuzz_mesh_ply (session 4): assimp ended the line "0 1 \r 0" at the CR, our
// check did not; every later item shifted and assimp's TriangulateProcess aborted.
TEST_F(PlyFiles, LoneCarriageReturnRefused) {
  const std::string p = data("fuzz_ply_lone_cr.ply");
  EXPECT_EQ(refusal(p), "mesh '" + p + "': PLY body: carriage return at offset 237 not followed by "
                        "a line feed (a line ends with LF or CR LF)");
}

// Found by fuzz/fuzz_mesh_ply: assimp reads one item per line, so a vertex line with a fourth
// value made the next line a face of 0 indices, which aborted assimp's post-processing.
TEST_F(PlyFiles, AsciiItemIsExactlyOneLine) {
  const std::string extra = write("extra.ply", kHeader + "0 0 0\n1 0 0\n0 1 0\n0 0 1 3\n" + kFaces);
  EXPECT_EQ(refusal(extra), "mesh '" + extra + "': PLY element vertex 3: '3' after the item's last value "
                            "(an ASCII PLY item is exactly one line)");
  const std::string split = write("split.ply", kHeader + "0 0\n0\n1 0 0\n0 1 0\n0 0 1\n" + kFaces);
  EXPECT_EQ(refusal(split), "mesh '" + split + "': PLY element vertex 0: the line ends before the item's "
                            "last value (an ASCII PLY item is exactly one line)");
}

// Found by fuzz/fuzz_mesh_ply (UBSan): a list length of 4e61 was cast to an integer before
// its range was checked.
TEST_F(PlyFiles, HugeAsciiCountsRefusedBeforeAnyCast) {
  const std::string p1 = write("len.ply", kHeader + kVertices + "4e61 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_EQ(refusal(p1), "mesh '" + p1 + "': PLY element face 0: list length '4e61' is not a count");
  const std::string p2 = write("idx.ply", kHeader + kVertices + "3 0 2 1e300\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_EQ(refusal(p2), "mesh '" + p2 + "': PLY element face 0: vertex index '1e300' out of range [0, 4)");
}

// Found by fuzz/fuzz_mesh_ply in a CI dry run: "+3" as a face's list length was 3 to strtod
// and not to assimp, whose triangulation then aborted. Counts are digits only; indices an
// optional '-' and digits.
TEST_F(PlyFiles, SignedOrDecimalCountsAndIndicesRefused) {
  const std::string p1 = write("plus.ply", kHeader + kVertices + "3 0 2 1\n+3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_EQ(refusal(p1), "mesh '" + p1 + "': PLY element face 1: list length '+3' is not a count (digits only)");
  const std::string p2 = write("dec.ply", kHeader + kVertices + "3.0 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_EQ(refusal(p2), "mesh '" + p2 + "': PLY element face 0: list length '3.0' is not a count (digits only)");
  const std::string p3 = write("idx1.ply", kHeader + kVertices + "3 0 2 +1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  EXPECT_EQ(refusal(p3), "mesh '" + p3 + "': PLY element face 0: vertex index '+1' is not an integer (an optional '-', then digits)");
}

TEST(MeshGuards, GltfOutOfRangeIndexRefusedNotDropped) {
  const std::string p = data("tetra_index_out_of_range.gltf");
  try {
    load_target_mesh(p, make_test_library());
    ADD_FAILURE() << "accepted with a face dropped";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "mesh '" + p + "': cannot use: assimp reports \"Some faces had out-of-range "
              "indices. Those faces were dropped.\" (a target with faces dropped is not the target "
              "in the file)");
  }
}

TEST(MeshGuards, InwardWindingRefused) {
  const std::string p = data("tetra_inward.obj");
  try {
    load_target_mesh(p, make_test_library());
    ADD_FAILURE() << "inward mesh accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "mesh '" + p + "': wound inward: signed volume -0.166667 m^3 < 0, so every face "
              "normal points into the body and each impulse would have the wrong sign. Reverse "
              "the winding of every face (counter-clockwise seen from outside)");
  }
}

TEST(MeshGuards, InconsistentWindingRefused) {
  const std::string p = data("tetra_one_face_flipped.obj");
  try {
    load_target_mesh(p, make_test_library());
    ADD_FAILURE() << "inconsistent mesh accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "mesh '" + p + "': inconsistent winding: 3 edges are traversed in the same "
              "direction by both faces that share it, e.g. (0, 1, 0) - (1, 0, 0) m; those faces' "
              "normals disagree about which side is outside. Re-orient the faces consistently "
              "(counter-clockwise seen from outside)");
  }
}

TEST(MeshGuards, WindingReportOfTheOutwardTetrahedron) {
  TargetMesh m;
  m.vertices_m = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const WindingReport r = check_winding(m);
  EXPECT_EQ(r.inconsistent_edge_count, 0u);
  EXPECT_NEAR(r.signed_volume_m3, 1.0 / 6.0, 1e-15);  // the volume, about any origin
  EXPECT_FALSE(r.inward());
  // A single open plate has no volume and is neither inward nor inconsistent.
  TargetMesh plate;
  plate.vertices_m = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  plate.triangles = {{0, 1, 2}};
  EXPECT_FALSE(check_winding(plate).inward());
}

// Only the five formats despin checks and fuzzes are read: a valid PLY named .dae (which
// assimp would otherwise hand to whichever importer guesses it) is refused by its extension,
// while the extension's case does not matter.
TEST_F(PlyFiles, OnlyTheCheckedFormatsAreRead) {
  EXPECT_EQ(refusal(write("tetra.dae", kHeader + kVertices + kFaces)),
            "mesh '" + (dir_ / "tetra.dae").string() +
                "': extension '.dae' is not a mesh format despin reads (allowed: .obj, .stl, .ply, .gltf, .glb)");
  EXPECT_NE(refusal(write("tetra", kHeader + kVertices + kFaces)).find("extension '' is not a mesh format"),
            std::string::npos);
  MeshLoadOptions opt;
  opt.default_material = "aluminium";
  EXPECT_EQ(load_target_mesh(write("TETRA.PLY", kHeader + kVertices + kFaces), make_test_library(), opt)
                .triangles.size(),
            4u);
}

}  // namespace
}  // namespace despin::geometry
