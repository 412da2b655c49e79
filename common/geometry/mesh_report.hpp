// Summary of a loaded target mesh for `despin inspect-mesh`: triangles, per-material areas,
// irradiable area, bounding box, closedness and (if closed) mass properties at a given mass.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mass_properties.hpp"
#include "geometry/target_mesh.hpp"
#include "physics/material.hpp"

namespace despin::geometry {

struct MaterialArea {
  std::string name;
  bool irradiable = true;
  int face_count = 0;
  double area_m2 = 0.0;
};

struct MeshReport {
  std::string source_path;
  int vertex_count = 0;
  int triangle_count = 0;
  std::vector<MaterialArea> materials;  // only materials that some face uses, library order
  double total_area_m2 = 0.0;
  double irradiable_area_m2 = 0.0;
  Vec3 bbox_min_m = Vec3::Zero();
  Vec3 bbox_max_m = Vec3::Zero();
  ClosednessReport closedness;
  std::optional<MassProperties> mass;  // set when closed and a mass was given
  std::string mass_error;              // why `mass` is empty although a mass was given
};

MeshReport make_mesh_report(const TargetMesh& mesh, const physics::MaterialLibrary& library,
                            std::optional<double> mass_kg = std::nullopt);

std::string format_mesh_report_text(const MeshReport& report);
nlohmann::json mesh_report_json(const MeshReport& report);

}  // namespace despin::geometry
