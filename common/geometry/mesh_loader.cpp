// Mesh loading (assimp, or despin's OBJ reader): triangles in the file's winding, vertices welded by exact
// position across the file's sub-meshes (OBJ splits per material), materials resolved by name.
#include "geometry/mesh_loader.hpp"
#include "geometry/format_point.hpp"

#include "geometry/mesh_source.hpp"
#include "geometry/gltf_check.hpp"
#include "geometry/mesh_winding.hpp"
#include "geometry/ply_header_check.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

namespace despin::geometry {

namespace {

std::string lower_extension(const std::string& path) {
  const size_t dot = path.find_last_of("./");
  if (dot == std::string::npos || path[dot] == '/') return "";
  std::string ext = path.substr(dot);
  for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return ext;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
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

  // Only the formats despin checks and fuzzes reach a reader: any other extension would make
  // assimp guess among its ~40 importers by content, none of them checked or fuzzed.
  const std::string ext = lower_extension(path);
  if (ext != ".obj" && ext != ".stl" && ext != ".ply" && ext != ".gltf" && ext != ".glb")
    throw std::runtime_error(who + ": extension '" + ext +
                             "' is not a mesh format despin reads (allowed: .obj, .stl, .ply, .gltf, .glb)");
  // assimp's PLY reader hangs or aborts on some malformed files: check them ourselves first.
  if (looks_like_ply(path)) check_ply_file(path);
  // assimp's glTF 2 reader trusts the file (a null read, a 64 GiB allocation): check it first.
  if (is_gltf_path(path)) check_gltf_file(path, who);

  const std::vector<SourceSubMesh> sources =
      ext == ".obj" ? read_obj(path, who) : read_with_assimp(path, who);
  return build_target_mesh(sources, path, library, options);
}

TargetMesh build_target_mesh(const std::vector<SourceSubMesh>& sources, const std::string& path,
                             const physics::MaterialLibrary& library, const MeshLoadOptions& options) {
  const std::string who = "mesh '" + path + "'";
  TargetMesh mesh;
  mesh.source_path = path;
  for (int i = 0; i < library.size(); ++i) mesh.material_names.push_back(library.by_index(i).name);

  std::map<std::array<double, 3>, int> weld;  // exact position → vertex index
  std::map<std::string, int> resolved;        // file material name → library index
  size_t degenerate = 0;
  std::string first_degenerate;

  for (const SourceSubMesh& am : sources) {
    const std::string& sub = am.name;
    const Mat3& L = am.linear;
    const Vec3& T = am.translation;
    const bool mirrored = L.determinant() < 0.0;  // a mirroring transform flips the winding

    // Material of this sub-mesh: the file's name, else default_material.
    const std::string& file_material = am.material;
    int material_index = -1;
    if (am.triangles.empty()) continue;  // points and lines are not surfaces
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

    std::vector<int> local_to_global(am.positions.size());
    for (size_t v = 0; v < am.positions.size(); ++v) {
      const Vec3& p = am.positions[v];
      const Vec3 x = options.scale * (L * p + T);
      if (!x.allFinite())
        throw std::runtime_error(who + ": vertex " + std::to_string(v) + " of sub-mesh '" + sub +
                                 "' (0-based, after joining identical vertices) is not finite: " +
                                 format_point(p) + " in file units");
      const auto [it, inserted] = weld.try_emplace({x.x(), x.y(), x.z()},
                                                   static_cast<int>(mesh.vertices_m.size()));
      if (inserted) mesh.vertices_m.push_back(x);
      local_to_global[v] = it->second;
    }
    for (size_t f = 0; f < am.triangles.size(); ++f) {
      const std::array<unsigned, 3>& face = am.triangles[f];
      for (unsigned k = 0; k < 3; ++k)
        if (face[k] >= am.positions.size())
          throw std::runtime_error(who + ": face " + std::to_string(f) + " of sub-mesh '" + sub +
                                   "' has vertex index " + std::to_string(face[k]) +
                                   ", out of range [0, " + std::to_string(am.positions.size()) + ")");
      Eigen::Vector3i t(local_to_global[face[0]], local_to_global[face[1]], local_to_global[face[2]]);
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
