// Closed, outward-wound primitive solids for generated target models and tests.
#pragma once

#include <vector>

#include "geometry/target_mesh.hpp"

namespace despin::geometry {

// Axis-aligned box centred at the origin, edge lengths size_m (x, y, z); 12 triangles.
TargetMesh make_box_mesh(const Vec3& size_m, int material = 0);

// Icosahedron subdivided `subdivisions` times (20·4^s faces), vertices on radius_m, centred.
TargetMesh make_icosphere_mesh(int subdivisions, double radius_m, int material = 0);

// Right prism over a convex polygon (counter-clockwise in x–y) from z0 to z1. With
// strip_width_m > 0 every face gets a border strip of that width (material strip_material)
// around its centre (side i: side_material[i]; caps: cap_material); the faces stay conforming
// (no T-junctions), so the prism is closed on its own.
struct PrismSpec {
  std::vector<Eigen::Vector2d> polygon_m;
  double z0_m = 0.0;
  double z1_m = 1.0;
  double strip_width_m = 0.0;
  std::vector<int> side_material;  // one per polygon side (side i runs from vertex i to i+1)
  int strip_material = 0;
  int cap_material = 0;
};
void append_prism(TargetMesh& mesh, const PrismSpec& spec);  // throws on a bad spec

}  // namespace despin::geometry
