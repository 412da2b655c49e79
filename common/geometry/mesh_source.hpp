// What a mesh file reader hands to load_target_mesh: sub-meshes with the file's material
// name, their placement and their triangles, before any welding or checking. Two readers
// produce it: assimp (STL, PLY, glTF) and despin's OBJ reader (obj_reader.cpp).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "physics/units.hpp"

namespace despin::geometry {

struct SourceSubMesh {
  std::string name;                             // for messages
  std::string material;                         // the file's material name; "" = none
  Mat3 linear = Mat3::Identity();               // placement: x = linear * p + translation
  Vec3 translation = Vec3::Zero();
  std::vector<Vec3> positions;                  // file units, as read (single precision)
  std::vector<std::array<unsigned, 3>> triangles;  // indices into positions, file winding
};

// assimp import (Triangulate, JoinIdenticalVertices), the node hierarchy flattened. Throws
// std::runtime_error "<who>: ..." (see assimp_import.hpp).
std::vector<SourceSubMesh> read_with_assimp(const std::string& path, const std::string& who);

// OBJ, strict, numbers by assimp's fast_atoreal_move: one sub-mesh per run of faces under
// one `usemtl` (and `o`/`g`). Throws std::runtime_error "<who>: OBJ ...".
std::vector<SourceSubMesh> read_obj(const std::string& path, const std::string& who);

}  // namespace despin::geometry
