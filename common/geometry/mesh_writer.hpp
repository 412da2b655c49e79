// Writes a TargetMesh as Wavefront OBJ with a companion MTL (one `usemtl` group per material).
#pragma once

#include <string>

#include "geometry/target_mesh.hpp"

namespace despin::geometry {

// obj_path ends in .obj; the .mtl is written beside it with the same stem. Face material
// names are mesh.material_names[face_material[f]]. Coordinates are written with 17
// significant digits, so a reader in double precision gets the vertices back exactly.
void write_obj_with_mtl(const TargetMesh& mesh, const std::string& obj_path,
                        const std::string& header_comment = "");

// The same files as strings (for comparing a regenerated model with the committed one).
struct ObjText {
  std::string obj;
  std::string mtl;
};
ObjText format_obj_with_mtl(const TargetMesh& mesh, const std::string& mtl_file_name,
                            const std::string& header_comment = "");

}  // namespace despin::geometry
