// TargetMesh per-face geometry and rigid placement.
#include "geometry/target_mesh.hpp"

namespace despin::geometry {

namespace {
Vec3 face_cross(const TargetMesh& m, int f) {
  const Eigen::Vector3i& t = m.triangles.at(static_cast<size_t>(f));
  const Vec3& a = m.vertices_m.at(static_cast<size_t>(t[0]));
  const Vec3& b = m.vertices_m.at(static_cast<size_t>(t[1]));
  const Vec3& c = m.vertices_m.at(static_cast<size_t>(t[2]));
  return (b - a).cross(c - a);  // length = 2·area, direction = outward for CCW winding
}
}  // namespace

Vec3 TargetMesh::face_normal(int f) const {
  const Vec3 n = face_cross(*this, f);
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();  // a degenerate face has no normal
}

double TargetMesh::face_area_m2(int f) const { return 0.5 * face_cross(*this, f).norm(); }

Vec3 TargetMesh::face_centroid_m(int f) const {
  const Eigen::Vector3i& t = triangles.at(static_cast<size_t>(f));
  return (vertices_m[static_cast<size_t>(t[0])] + vertices_m[static_cast<size_t>(t[1])] +
          vertices_m[static_cast<size_t>(t[2])]) /
         3.0;
}

void TargetMesh::translate(const Vec3& offset_m) {
  for (Vec3& v : vertices_m) v += offset_m;
}

void TargetMesh::rotate(const Mat3& R) {
  for (Vec3& v : vertices_m) v = R * v;
}

}  // namespace despin::geometry
