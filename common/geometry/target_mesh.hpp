// Triangle mesh of a target in its body frame B (metres, origin at the centre of mass once
// placed), with one material index per face into a MaterialLibrary.
#pragma once

#include <string>
#include <vector>

#include "physics/units.hpp"

namespace despin::geometry {

struct TargetMesh {
  std::string source_path;                 // for messages
  std::vector<Vec3> vertices_m;            // B frame [m]
  std::vector<Eigen::Vector3i> triangles;  // counter-clockwise seen from outside (outward normal)
  std::vector<int> face_material;          // index into the MaterialLibrary, one per triangle
  std::vector<std::string> material_names; // library names, indexed like the library

  Vec3 face_normal(int f) const;           // outward unit normal
  double face_area_m2(int f) const;
  Vec3 face_centroid_m(int f) const;
  void translate(const Vec3& offset_m);    // vertices += offset
  void rotate(const Mat3& R);              // vertices = R · vertices
};

}  // namespace despin::geometry
