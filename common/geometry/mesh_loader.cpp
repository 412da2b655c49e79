// Mesh loading with assimp: triangles in the file's winding, vertices welded by exact
// position across the file's sub-meshes (OBJ splits per material), materials resolved by name.
#include "geometry/mesh_loader.hpp"
#include "geometry/format_point.hpp"

#include "geometry/assimp_import.hpp"
#include "geometry/gltf_check.hpp"
#include "geometry/mesh_winding.hpp"
#include "geometry/ply_header_check.hpp"

#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

namespace despin::geometry {

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

Mat3 linear_part(const aiMatrix4x4& m) {
  Mat3 r;
  r << m.a1, m.a2, m.a3, m.b1, m.b2, m.b3, m.c1, m.c2, m.c3;
  return r;
}

Vec3 translation_part(const aiMatrix4x4& m) { return Vec3(m.a4, m.b4, m.c4); }

// Flattens the node hierarchy: each mesh instance with its accumulated transform.
void collect_instances(const aiNode* node, const aiMatrix4x4& parent,
                       std::vector<std::pair<unsigned, aiMatrix4x4>>& out) {
  const aiMatrix4x4 world = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) out.emplace_back(node->mMeshes[i], world);
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    collect_instances(node->mChildren[i], world, out);
}

}  // namespace

TargetMesh load_target_mesh(const std::string& path, const physics::MaterialLibrary& library,
                            const MeshLoadOptions& options) {
  const std::string who = "mesh '" + path + "'";
  if (!(options.scale > 0.0) || !std::isfinite(options.scale)) {
    std::ostringstream s;
    s << who << ": scale = " << options.scale << " must be finite and > 0";
    throw std::invalid_argument(s.str());
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error(who + ": file not found (or not a regular file)");
  if (std::filesystem::file_size(path, ec) == 0 && !ec)
    throw std::runtime_error(who + ": file is empty");

  // assimp's PLY reader hangs or aborts on some malformed files: check them ourselves first.
  if (looks_like_ply(path)) check_ply_file(path);
  // assimp's glTF 2 reader trusts the file (a null read, a 64 GiB allocation): check it first.
  if (is_gltf_path(path)) check_gltf_file(path, who);

  // Triangulate splits polygons; JoinIdenticalVertices gives shared indices. Deliberately NOT
  // FindDegenerates / FindInvalidData / GenNormals: those would drop or alter exactly the faces
  // and values our own checks must see.
  const ImportedScene scene(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices, who);

  std::vector<std::pair<unsigned, aiMatrix4x4>> instances;
  collect_instances(scene->mRootNode, aiMatrix4x4(), instances);

  TargetMesh mesh;
  mesh.source_path = path;
  for (int i = 0; i < library.size(); ++i) mesh.material_names.push_back(library.by_index(i).name);

  std::map<std::array<double, 3>, int> weld;  // exact position → vertex index
  std::map<std::string, int> resolved;        // file material name → library index
  size_t degenerate = 0;
  std::string first_degenerate;

  for (const auto& [mesh_index, transform] : instances) {
    const aiMesh* am = scene->mMeshes[mesh_index];
    const std::string sub = am->mName.length > 0 ? am->mName.C_Str() : std::to_string(mesh_index);
    const Mat3 L = linear_part(transform);
    const Vec3 T = translation_part(transform);
    const bool mirrored = L.determinant() < 0.0;  // a mirroring transform flips the winding

    // Material of this sub-mesh: the file's name, else default_material.
    std::string file_material;
    if (am->mMaterialIndex < scene->mNumMaterials) {
      aiString name;
      if (scene->mMaterials[am->mMaterialIndex]->Get(AI_MATKEY_NAME, name) == AI_SUCCESS)
        file_material = name.C_Str();
    }
    if (file_material == AI_DEFAULT_MATERIAL_NAME) file_material.clear();  // assimp's filler
    int material_index = -1;
    bool has_triangles = false;
    for (unsigned f = 0; f < am->mNumFaces; ++f) has_triangles |= am->mFaces[f].mNumIndices == 3;
    if (!has_triangles) continue;  // points and lines are not surfaces
    {
      std::string lib_name = file_material;
      if (file_material.empty()) {
        if (options.default_material.empty())
          throw std::runtime_error(who + ": sub-mesh '" + sub +
                                   "' has faces without a material name and no "
                                   "default_material was given");
        lib_name = options.default_material;
      } else if (auto it = options.material_map.find(file_material);
                 it != options.material_map.end()) {
        lib_name = it->second;
      }
      auto it = resolved.find(lib_name);
      if (it == resolved.end()) {
        if (!library.contains(lib_name))
          throw std::runtime_error(
              who + ": unknown material '" + lib_name + "'" +
              (lib_name != file_material && !file_material.empty()
                   ? " (mapped from '" + file_material + "')"
                   : "") +
              " on sub-mesh '" + sub + "'; known materials: " + join(library.names()));
        it = resolved.emplace(lib_name, library.index_of(lib_name)).first;
      }
      material_index = it->second;
    }

    std::vector<int> local_to_global(am->mNumVertices);
    for (unsigned v = 0; v < am->mNumVertices; ++v) {
      const aiVector3D& p = am->mVertices[v];
      const Vec3 x = options.scale * (L * Vec3(p.x, p.y, p.z) + T);
      if (!x.allFinite())
        throw std::runtime_error(who + ": vertex " + std::to_string(v) + " of sub-mesh '" + sub +
                                 "' (0-based, after joining identical vertices) is not finite: " +
                                 format_point(Vec3(p.x, p.y, p.z)) + " in file units");
      const auto [it, inserted] = weld.try_emplace({x.x(), x.y(), x.z()},
                                                   static_cast<int>(mesh.vertices_m.size()));
      if (inserted) mesh.vertices_m.push_back(x);
      local_to_global[v] = it->second;
    }
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points/lines left by Triangulate
      for (unsigned k = 0; k < 3; ++k)
        if (face.mIndices[k] >= am->mNumVertices)
          throw std::runtime_error(who + ": face " + std::to_string(f) + " of sub-mesh '" + sub +
                                   "' has vertex index " + std::to_string(face.mIndices[k]) +
                                   ", out of range [0, " + std::to_string(am->mNumVertices) + ")");
      Eigen::Vector3i t(local_to_global[face.mIndices[0]], local_to_global[face.mIndices[1]],
                        local_to_global[face.mIndices[2]]);
      if (mirrored) std::swap(t[1], t[2]);
      mesh.triangles.push_back(t);
      mesh.face_material.push_back(material_index);
      const int fi = static_cast<int>(mesh.triangles.size()) - 1;
      const double area = mesh.face_area_m2(fi);
      if (area < options.degenerate_area_tolerance_m2) {
        if (degenerate == 0) {
          std::ostringstream s;
          s << "face " << f << " of sub-mesh '" << sub << "' with vertices "
            << format_point(mesh.vertices_m[static_cast<size_t>(t[0])]) << ", "
            << format_point(mesh.vertices_m[static_cast<size_t>(t[1])]) << ", "
            << format_point(mesh.vertices_m[static_cast<size_t>(t[2])]) << " has area " << area
            << " m^2";
          first_degenerate = s.str();
        }
        ++degenerate;
      }
    }
  }

  if (mesh.triangles.empty()) throw std::runtime_error(who + ": contains no triangles");
  if (degenerate > 0) {
    std::ostringstream s;
    s << who << ": " << degenerate << " degenerate triangle" << (degenerate == 1 ? "" : "s")
      << " (area below degenerate_area_tolerance_m2 = " << options.degenerate_area_tolerance_m2
      << "), e.g. " << first_degenerate;
    throw std::runtime_error(s.str());
  }
  require_outward_winding(mesh);
  bool any_irradiable = false;
  for (const auto& [name, index] : resolved) any_irradiable |= library.by_index(index).irradiable;
  if (!any_irradiable) {
    std::vector<std::string> used;
    for (const auto& [name, index] : resolved) used.push_back(name);
    throw std::runtime_error(who + ": no irradiable face: every face's material (" + join(used) +
                             ") is irradiable: false");
  }
  return mesh;
}

}  // namespace despin::geometry
