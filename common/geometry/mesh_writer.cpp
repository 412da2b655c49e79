#include "geometry/mesh_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace despin::geometry {

namespace {
// Viewer colours only (no physics): grey metal, blue cells, red for never-irradiate (paper Fig. 4).
const char* display_colour(const std::string& material) {
  if (material == "solar_cell") return "0.1 0.15 0.45";
  if (material == "edge" || material == "thruster") return "0.8 0.1 0.1";
  if (material == "mli_kapton") return "0.85 0.65 0.2";
  return "0.7 0.7 0.7";
}
}  // namespace

ObjText format_obj_with_mtl(const TargetMesh& mesh, const std::string& mtl_file_name,
                            const std::string& header_comment) {
  if (mesh.face_material.size() != mesh.triangles.size())
    throw std::invalid_argument("write OBJ '" + mesh.source_path +
                                "': face_material size differs from the triangle count");
  ObjText out;
  std::ostringstream obj;
  std::istringstream comment(header_comment);
  for (std::string line; std::getline(comment, line);) obj << "# " << line << "\n";
  obj << "mtllib " << mtl_file_name << "\n";
  char buf[128];
  for (const Vec3& v : mesh.vertices_m) {
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
    obj << buf;
  }
  std::ostringstream mtl;
  mtl << "# materials of " << mtl_file_name << ": names resolve in deploy/materials.pbtxt\n";
  for (size_t m = 0; m < mesh.material_names.size(); ++m) {
    bool used = false;
    for (int fm : mesh.face_material) used |= fm == static_cast<int>(m);
    if (!used) continue;
    mtl << "newmtl " << mesh.material_names[m] << "\nKd " << display_colour(mesh.material_names[m])
        << "\n";
    obj << "usemtl " << mesh.material_names[m] << "\n";
    for (size_t f = 0; f < mesh.triangles.size(); ++f) {
      if (mesh.face_material[f] != static_cast<int>(m)) continue;
      const Eigen::Vector3i& t = mesh.triangles[f];
      obj << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
    }
  }
  out.obj = obj.str();
  out.mtl = mtl.str();
  return out;
}

void write_obj_with_mtl(const TargetMesh& mesh, const std::string& obj_path,
                        const std::string& header_comment) {
  const std::filesystem::path p(obj_path);
  const std::filesystem::path mtl = std::filesystem::path(p).replace_extension(".mtl");
  const ObjText text = format_obj_with_mtl(mesh, mtl.filename().string(), header_comment);
  for (const auto& [path, content] : {std::pair{p, text.obj}, std::pair{mtl, text.mtl}}) {
    std::ofstream f(path, std::ios::binary);
    f << content;
    if (!f) throw std::runtime_error("cannot write '" + path.string() + "'");
  }
}

}  // namespace despin::geometry
