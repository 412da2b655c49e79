// Issue 14: glTF 2 files are checked against the glTF 2.0 structure before assimp 5.2 reads
// them (its reader trusts the file: a null read, a 64 GiB allocation). Each case is the
// tetrahedron of tests/data/meshes/tetra.gltf with one field broken, and the exact message.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

#include "geometry/mesh_loader.hpp"
#include "geometry_test_support.hpp"

namespace despin::geometry {
namespace {

using nlohmann::json;
using test::make_test_library;
using test::source_path;

std::string data(const std::string& name) { return source_path("tests/data/meshes/" + name); }

json tetra() {
  std::ifstream in(data("tetra.gltf"));
  return json::parse(in);
}

class GltfFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("despin_gltf_check_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& bytes) {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  // The tetrahedron with `edit` applied, written as a .gltf; returns its path.
  std::string variant(const std::function<void(json&)>& edit) {
    json doc = tetra();
    edit(doc);
    std::string name = std::to_string(++n_);  // (not "t" + ...: GCC 12's -Wrestrict false positive)
    name += ".gltf";
    return write(name, doc.dump(1));
  }
  static TargetMesh load(const std::string& path) {
    MeshLoadOptions opt;
    opt.default_material = "aluminium";
    return load_target_mesh(path, make_test_library(), opt);
  }
  // The message load_target_mesh throws, without "mesh '<path>': " (fails when accepted).
  static std::string refusal(const std::string& path) {
    try {
      load(path);
      ADD_FAILURE() << path << " was accepted";
    } catch (const std::runtime_error& e) {
      const std::string prefix = "mesh '" + path + "': ";
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
      return what.substr(what.rfind(prefix, 0) == 0 ? prefix.size() : 0);
    }
    return "";
  }
  std::filesystem::path dir_;
  int n_ = 0;
};

// Found by fuzz/fuzz_mesh_gltf (session 4): assimp read a null pointer (SEGV) on a primitive
// whose POSITION key was damaged, and asked for 0xffffffff8 bytes on a LINE_STRIP of 0
// vertices (its face count n - 1 wrapped around). The fuzzer's own inputs, then each cause.
TEST_F(GltfFiles, FuzzerFindsRefusedBeforeAssimp) {
  // The first input also lacks an index accessor's componentType (checked first).
  EXPECT_EQ(refusal(data("fuzz_gltf_no_position.gltf")),
            "glTF accessors[1].componentType: missing (required by glTF 2.0)");
  EXPECT_EQ(refusal(variant([](json& d) {
              auto& attrs = d["meshes"][0]["primitives"][0]["attributes"];
              attrs["PO*ITION"] = attrs["POSITION"];
              attrs.erase("POSITION");
            })),
            "glTF meshes[0].primitives[0].attributes: no POSITION (every primitive needs its vertex "
            "positions)");
  // The second also has bytes that are not UTF-8 in a key, which assimp's JSON reader took.
  EXPECT_EQ(refusal(data("fuzz_gltf_line_strip_wrap.gltf")),
            "cannot parse: not glTF JSON: parse error at line 5, column 5: syntax error while parsing "
            "object key - invalid string: ill-formed UTF-8 byte; last read: '\"g\x9C'; expected "
            "string literal");
  EXPECT_EQ(refusal(variant([](json& d) {
              auto& prim = d["meshes"][0]["primitives"][0];
              prim["mode"] = 3;
              prim.erase("indices");
              prim["attributes"]["XOSITION"] = 0;
              prim["attributes"].erase("POSITION");
            })),
            "glTF meshes[0].primitives[0].attributes: no POSITION (every primitive needs its vertex "
            "positions)");
  EXPECT_EQ(refusal(variant([](json& d) { d["meshes"][0]["primitives"][0].erase("indices"); })),
            "glTF meshes[0].primitives[0]: mode 4 (TRIANGLES) with 4 vertices; allowed at least 3, a "
            "multiple of 3");
  EXPECT_EQ(refusal(variant([](json& d) {
              d["meshes"][0]["primitives"][0]["mode"] = 3;
              d["accessors"][1]["count"] = 1;
            })),
            "glTF meshes[0].primitives[0]: mode 3 (LINE_STRIP) with 1 vertices; allowed at least 2");
  EXPECT_EQ(refusal(variant([](json& d) { d["meshes"][0]["primitives"][0]["mode"] = 7; })),
            "glTF meshes[0].primitives[0].mode: = 7; allowed an integer in [0, 6]");
}

TEST_F(GltfFiles, EveryAccessorLiesInsideItsBufferViewAndBuffer) {
  EXPECT_EQ(refusal(variant([](json& d) { d["accessors"][0]["count"] = 5; })),
            "glTF accessors[0].count: = 5: its elements end at byte 60 of a 48-byte bufferView; "
            "allowed [1, 4]");
  EXPECT_EQ(refusal(variant([](json& d) { d["accessors"][1]["count"] = 4294967295u; })),
            "glTF accessors[1].count: = 4294967295; allowed an integer in [1, 24]");
  EXPECT_EQ(refusal(variant([](json& d) { d["accessors"][1]["byteOffset"] = 3; })),
            "glTF accessors[1].byteOffset: = 3 is not aligned to the 2-byte component");
  EXPECT_EQ(refusal(variant([](json& d) { d["bufferViews"][1]["byteLength"] = 100; })),
            "glTF bufferViews[1].byteLength: = 100; allowed an integer in [1, 24]");
  EXPECT_EQ(refusal(variant([](json& d) { d["buffers"][0]["byteLength"] = 68719476736u; })),
            "glTF buffers[0].byteLength: = 68719476736; allowed an integer in [1, 4294967296]");
  EXPECT_EQ(refusal(variant([](json& d) { d["buffers"][0]["byteLength"] = 1000; })),
            "glTF buffers[0].byteLength: = 1000 but its data holds 72 bytes; allowed [1, 72]");
  EXPECT_EQ(refusal(variant([](json& d) { d["accessors"][0]["bufferView"] = 2; })),
            "glTF accessors[0].bufferView: = 2 is not an index into bufferViews (2 entries; allowed "
            "[0, 2))");
  EXPECT_EQ(refusal(variant([](json& d) { d["accessors"][0]["count"] = 4.0; })),
            "glTF accessors[0].count: = 4.0; allowed an integer in [1, 48]");
}

TEST_F(GltfFiles, AttributesAndIndicesHaveTheShapesTheSpecificationNames) {
  EXPECT_EQ(refusal(variant([](json& d) { d["accessors"][0]["type"] = "VEC2"; })),
            "glTF meshes[0].primitives[0].attributes.POSITION: accessor is VEC2 of componentType "
            "5126; allowed VEC3 of 5126 (float)");
  EXPECT_EQ(refusal(variant([](json& d) { d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 1; })),
            "glTF meshes[0].primitives[0].attributes.NORMAL: accessor of 12 elements; allowed 4 (the "
            "POSITION count)");
  EXPECT_EQ(refusal(variant([](json& d) { d["meshes"][0]["primitives"][0]["indices"] = 0; })),
            "glTF meshes[0].primitives[0].indices: accessor is VEC3 of componentType 5126; allowed "
            "SCALAR of 5121, 5123 or 5125 (unsigned)");
}

TEST_F(GltfFiles, NodesFormTreesAndJsonIsUnambiguous) {
  EXPECT_EQ(refusal(variant([](json& d) {
              d["nodes"].push_back({{"children", {0}}});
              d["nodes"][0]["children"] = {1};
            })),
            "glTF nodes[0]: is its own ancestor (the nodes must form trees)");
  EXPECT_EQ(refusal(variant([](json& d) { d["nodes"][0]["children"] = {0}; })),
            "glTF nodes[0].children[0]: = 0 is the node itself (the nodes must form trees)");
  EXPECT_EQ(refusal(variant([](json& d) { d["asset"]["version"] = "1.0"; })),
            "glTF asset.version: \"1.0\"; despin reads glTF 2.x only");
  std::string text = tetra().dump();
  text.insert(text.find("\"POSITION\""), "\"POSITION\":1,");
  EXPECT_EQ(refusal(write("dup.gltf", text)), "glTF key \"POSITION\" appears twice in one object");
  json deep = json::array();
  for (int i = 0; i < 70; ++i) deep = json::array({deep});
  EXPECT_EQ(refusal(variant([&](json& d) { d["extras"] = deep; })),
            "glTF JSON nested deeper than 64 levels");
}

TEST_F(GltfFiles, BuffersComeFromTheFileOnly) {
  EXPECT_EQ(refusal(variant([](json& d) { d["buffers"][0]["uri"] = "/dev/zero"; })),
            "glTF buffers[0].uri: '/dev/zero' is not a regular file");
  EXPECT_EQ(refusal(variant([](json& d) { d["buffers"][0]["uri"] = "data:application/octet-stream,AAAA"; })),
            "glTF buffers[0].uri: a data URI must be \"data:<type>;base64,<data>\"");
  // The same bytes in a file next to the .gltf load as the data URI did.
  const std::string uri = tetra()["buffers"][0]["uri"];
  const std::string p = variant([](json& d) { d["buffers"][0]["uri"] = "tetra.bin"; });
  const std::string b64 = uri.substr(uri.find(',') + 1);
  std::string bin;
  for (size_t i = 0; i + 3 < b64.size(); i += 4) {
    uint32_t v = 0;
    int pad = 0;
    for (size_t k = 0; k < 4; ++k) {
      const char c = b64[i + k];
      const int x = c >= 'A' && c <= 'Z' ? c - 'A' : c >= 'a' && c <= 'z' ? c - 'a' + 26
                  : c >= '0' && c <= '9' ? c - '0' + 52 : c == '+' ? 62 : c == '/' ? 63 : (++pad, 0);
      v = (v << 6) | static_cast<uint32_t>(x);
    }
    for (int k = 0; k < 3 - pad; ++k) bin.push_back(static_cast<char>((v >> (16 - 8 * k)) & 0xff));
  }
  ASSERT_EQ(bin.size(), 72u);
  write("tetra.bin", bin);
  EXPECT_EQ(load(p).triangles.size(), 4u);
  // And as a .glb (JSON chunk + BIN chunk), which assimp's glTF 2 reader also reads.
  json doc = tetra();
  doc["buffers"][0].erase("uri");
  std::string js = doc.dump();
  while (js.size() % 4 != 0) js.push_back(' ');
  auto le32 = [](uint32_t v) { return std::string{char(v), char(v >> 8), char(v >> 16), char(v >> 24)}; };
  const std::string glb = "glTF" + le32(2) + le32(static_cast<uint32_t>(28 + js.size() + bin.size())) +
                          le32(static_cast<uint32_t>(js.size())) + "JSON" + js +
                          le32(static_cast<uint32_t>(bin.size())) + std::string("BIN\0", 4) + bin;
  EXPECT_EQ(load(write("tetra.glb", glb)).triangles.size(), 4u);
  EXPECT_EQ(refusal(write("cut.glb", glb.substr(0, glb.size() - 8))),
            "glTF GLB header: length " + std::to_string(glb.size()) + " but the file has " +
                std::to_string(glb.size() - 8) + " bytes");
}

}  // namespace
}  // namespace despin::geometry
