// Loads OBJ (despin's reader, obj_reader.cpp), STL, PLY and glTF 2.0 (assimp) and resolves
// face materials.
#pragma once

#include <map>
#include <string>

#include "geometry/mesh_source.hpp"
#include "geometry/target_mesh.hpp"
#include "physics/material.hpp"

namespace despin::geometry {

struct MeshLoadOptions {
  double scale = 1.0;                              // file units → m
  std::map<std::string, std::string> material_map; // mesh material name → library name
  std::string default_material;                    // for faces without a material name
  double degenerate_area_tolerance_m2 = 1e-12;     // faces below are degenerate
};

// Throws std::runtime_error with one clear message (file, what, where): missing/empty/
// unparseable file, NaN/inf vertices, degenerate triangles (with count), unknown material
// (names the mesh, the material and the known names), no irradiable face.
TargetMesh load_target_mesh(const std::string& path, const physics::MaterialLibrary& library,
                            const MeshLoadOptions& options = {});

// The part of load_target_mesh after the reader: materials resolved, vertices welded by exact
// position across sub-meshes, non-finite vertices, bad indices, degenerate faces, winding and
// irradiability checked (the same checks for every reader). `path` names the file in messages.
TargetMesh build_target_mesh(const std::vector<SourceSubMesh>& sources, const std::string& path,
                             const physics::MaterialLibrary& library, const MeshLoadOptions& options);

}  // namespace despin::geometry
