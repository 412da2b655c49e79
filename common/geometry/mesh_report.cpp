// Mesh report: figures from the mesh itself, formatted as text and as JSON.
#include "geometry/mesh_report.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace despin::geometry {

namespace {

nlohmann::json vec_json(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

nlohmann::json mat_json(const Mat3& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2)});
  return rows;
}

std::string fmt(const char* format, double a, double b, double c) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

}  // namespace

MeshReport make_mesh_report(const TargetMesh& mesh, const physics::MaterialLibrary& library,
                            std::optional<double> mass_kg) {
  MeshReport r;
  r.source_path = mesh.source_path;
  r.vertex_count = static_cast<int>(mesh.vertices_m.size());
  r.triangle_count = static_cast<int>(mesh.triangles.size());
  if (mesh.face_material.size() != mesh.triangles.size())
    throw std::invalid_argument("mesh report of '" + mesh.source_path +
                                "': face_material has " +
                                std::to_string(mesh.face_material.size()) + " entries for " +
                                std::to_string(mesh.triangles.size()) + " triangles");
  std::vector<MaterialArea> per(static_cast<size_t>(library.size()));
  for (int i = 0; i < library.size(); ++i) {
    per[static_cast<size_t>(i)].name = library.by_index(i).name;
    per[static_cast<size_t>(i)].irradiable = library.by_index(i).irradiable;
  }
  for (int f = 0; f < r.triangle_count; ++f) {
    MaterialArea& m = per.at(static_cast<size_t>(mesh.face_material[static_cast<size_t>(f)]));
    const double a = mesh.face_area_m2(f);
    ++m.face_count;
    m.area_m2 += a;
    r.total_area_m2 += a;
    if (m.irradiable) r.irradiable_area_m2 += a;
  }
  for (const MaterialArea& m : per)
    if (m.face_count > 0) r.materials.push_back(m);
  if (!mesh.vertices_m.empty()) {
    r.bbox_min_m = r.bbox_max_m = mesh.vertices_m.front();
    for (const Vec3& v : mesh.vertices_m) {
      r.bbox_min_m = r.bbox_min_m.cwiseMin(v);
      r.bbox_max_m = r.bbox_max_m.cwiseMax(v);
    }
  }
  r.closedness = check_closed(mesh);
  if (mass_kg) {
    try {
      r.mass = compute_mass_properties(mesh, *mass_kg);
    } catch (const std::exception& e) {
      r.mass_error = e.what();
    }
  }
  return r;
}

std::string format_mesh_report_text(const MeshReport& r) {
  std::ostringstream s;
  s << "mesh: " << r.source_path << "\n";
  s << "vertices: " << r.vertex_count << ", triangles: " << r.triangle_count << "\n";
  s << "materials:\n";
  for (const MaterialArea& m : r.materials) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "  %-22s %-14s %7d faces %12.6f m^2\n", m.name.c_str(),
                  m.irradiable ? "irradiable" : "not irradiable", m.face_count, m.area_m2);
    s << buf;
  }
  s << fmt("total area: %.6f m^2, irradiable: %.6f m^2 (%.1f %%)\n", r.total_area_m2,
           r.irradiable_area_m2,
           r.total_area_m2 > 0 ? 100.0 * r.irradiable_area_m2 / r.total_area_m2 : 0.0);
  s << "bounding box min [m]: " << fmt("%.6f %.6f %.6f", r.bbox_min_m.x(), r.bbox_min_m.y(), r.bbox_min_m.z())
    << "\n";
  s << "bounding box max [m]: " << fmt("%.6f %.6f %.6f", r.bbox_max_m.x(), r.bbox_max_m.y(), r.bbox_max_m.z())
    << "\n";
  const Vec3 ext = r.bbox_max_m - r.bbox_min_m;
  s << "extent [m]: " << fmt("%.6f %.6f %.6f", ext.x(), ext.y(), ext.z()) << "\n";
  if (r.closedness.closed())
    s << "closed: yes (" << r.closedness.edge_count << " edges)\n";
  else
    s << "closed: no (" << r.closedness.open_edge_count << " open edges of "
      << r.closedness.edge_count << ")\n";
  if (r.mass) {
    const MassProperties& mp = *r.mass;
    s << fmt("mass: %.6g kg, volume: %.6g m^3, density: %.6g kg/m^3\n", mp.mass_kg,
             mp.volume_m3, mp.mass_kg / mp.volume_m3);
    s << "centre of mass [m]: "
      << fmt("%.6f %.6f %.6f", mp.center_of_mass_m.x(), mp.center_of_mass_m.y(), mp.center_of_mass_m.z())
      << "\n";
    s << "inertia about the centre of mass [kg m^2]:\n";
    for (int i = 0; i < 3; ++i)
      s << "  " << fmt("%14.6f %14.6f %14.6f", mp.inertia_about_com_kgm2(i, 0),
                       mp.inertia_about_com_kgm2(i, 1), mp.inertia_about_com_kgm2(i, 2))
        << "\n";
    s << "principal moments [kg m^2] (ascending): "
      << fmt("%.6f %.6f %.6f", mp.principal_moments_kgm2.x(), mp.principal_moments_kgm2.y(),
             mp.principal_moments_kgm2.z())
      << "\n";
  } else if (!r.mass_error.empty()) {
    s << "mass properties: not available: " << r.mass_error << "\n";
  }
  return s.str();
}

nlohmann::json mesh_report_json(const MeshReport& r) {
  nlohmann::json j;
  j["source_path"] = r.source_path;
  j["vertex_count"] = r.vertex_count;
  j["triangle_count"] = r.triangle_count;
  j["materials"] = nlohmann::json::array();
  for (const MaterialArea& m : r.materials)
    j["materials"].push_back({{"name", m.name},
                              {"irradiable", m.irradiable},
                              {"face_count", m.face_count},
                              {"area_m2", m.area_m2}});
  j["total_area_m2"] = r.total_area_m2;
  j["irradiable_area_m2"] = r.irradiable_area_m2;
  j["bbox_min_m"] = vec_json(r.bbox_min_m);
  j["bbox_max_m"] = vec_json(r.bbox_max_m);
  j["closed"] = r.closedness.closed();
  j["edge_count"] = r.closedness.edge_count;
  j["open_edge_count"] = r.closedness.open_edge_count;
  if (r.mass) {
    const MassProperties& mp = *r.mass;
    j["mass_properties"] = {{"mass_kg", mp.mass_kg},
                            {"volume_m3", mp.volume_m3},
                            {"density_kg_m3", mp.mass_kg / mp.volume_m3},
                            {"center_of_mass_m", vec_json(mp.center_of_mass_m)},
                            {"inertia_about_com_kgm2", mat_json(mp.inertia_about_com_kgm2)},
                            {"principal_moments_kgm2", vec_json(mp.principal_moments_kgm2)},
                            {"principal_axes", mat_json(mp.principal_axes)}};
  } else if (!r.mass_error.empty()) {
    j["mass_error"] = r.mass_error;
  }
  return j;
}

}  // namespace despin::geometry
