// Winding checks (see mesh_winding.hpp).
#include "geometry/mesh_winding.hpp"
#include "geometry/format_point.hpp"

#include <array>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace despin::geometry {
WindingReport check_winding(const TargetMesh& mesh) {
  WindingReport r;
  if (mesh.vertices_m.empty() || mesh.triangles.empty()) return r;
  // Vertices welded by exact position, as the closedness check does.
  std::map<std::array<double, 3>, int> first;
  std::vector<int> id(mesh.vertices_m.size());
  Vec3 lo = mesh.vertices_m[0], hi = mesh.vertices_m[0], centroid = Vec3::Zero();
  for (size_t i = 0; i < mesh.vertices_m.size(); ++i) {
    const Vec3& v = mesh.vertices_m[i];
    id[i] = first.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(i)).first->second;
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
    centroid += v;
  }
  centroid /= static_cast<double>(mesh.vertices_m.size());
  const Vec3 box = hi - lo;
  r.bounding_box_volume_m3 = box.x() * box.y() * box.z();
  if (r.bounding_box_volume_m3 == 0.0) r.bounding_box_volume_m3 = box.squaredNorm() * box.norm();

  struct Uses {
    int forward = 0;   // low id → high id
    int backward = 0;  // high id → low id
  };
  std::map<std::pair<int, int>, Uses> edges;
  double six_volume = 0.0;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Vec3 a = mesh.vertices_m[static_cast<size_t>(t[0])] - centroid;
    const Vec3 b = mesh.vertices_m[static_cast<size_t>(t[1])] - centroid;
    const Vec3 c = mesh.vertices_m[static_cast<size_t>(t[2])] - centroid;
    six_volume += a.dot(b.cross(c));
    for (int k = 0; k < 3; ++k) {
      const int p = id[static_cast<size_t>(t[k])], q = id[static_cast<size_t>(t[(k + 1) % 3])];
      if (p < q) ++edges[{p, q}].forward;
      else ++edges[{q, p}].backward;
    }
  }
  r.signed_volume_m3 = six_volume / 6.0;
  for (const auto& [key, uses] : edges) {
    const bool same_way = (uses.forward == 2 && uses.backward == 0) ||
                          (uses.forward == 0 && uses.backward == 2);
    if (!same_way) continue;
    if (r.inconsistent_edge_count == 0) {
      r.example_edge_a_m = mesh.vertices_m[static_cast<size_t>(key.first)];
      r.example_edge_b_m = mesh.vertices_m[static_cast<size_t>(key.second)];
    }
    ++r.inconsistent_edge_count;
  }
  return r;
}

void require_outward_winding(const TargetMesh& mesh) {
  const WindingReport r = check_winding(mesh);
  const std::string who = "mesh '" + mesh.source_path + "'";
  if (r.inconsistent_edge_count > 0) {
    std::ostringstream s;
    s << who << ": inconsistent winding: " << r.inconsistent_edge_count << " edge"
      << (r.inconsistent_edge_count == 1 ? " is" : "s are")
      << " traversed in the same direction by both faces that share it, e.g. "
      << format_point(r.example_edge_a_m) << " - " << format_point(r.example_edge_b_m)
      << " m; those faces' normals disagree about which side is "
         "outside. Re-orient the faces consistently (counter-clockwise seen from outside)";
    throw std::runtime_error(s.str());
  }
  if (r.inward()) {
    std::ostringstream s;
    s << who << ": wound inward: signed volume " << r.signed_volume_m3
      << " m^3 < 0, so every face normal points into the body and each impulse would have the "
         "wrong sign. Reverse the winding of every face (counter-clockwise seen from outside)";
    throw std::runtime_error(s.str());
  }
}

}  // namespace despin::geometry
