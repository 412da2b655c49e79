// Volume integrals of a closed triangle mesh by the divergence theorem: the solid is the
// signed sum of tetrahedra (r0, a, b, c) over the faces, r0 a reference point.
#include "geometry/mass_properties.hpp"
#include "geometry/format_point.hpp"

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace despin::geometry {

namespace {

// Canonical vertex ids by exact position, so duplicated vertices at one place weld.
std::vector<int> weld_by_position(const TargetMesh& mesh) {
  std::map<std::array<double, 3>, int> first;
  std::vector<int> id(mesh.vertices_m.size());
  for (size_t i = 0; i < mesh.vertices_m.size(); ++i) {
    const Vec3& v = mesh.vertices_m[i];
    id[i] = first.try_emplace({v.x(), v.y(), v.z()}, static_cast<int>(i)).first->second;
  }
  return id;
}

}  // namespace

ClosednessReport check_closed(const TargetMesh& mesh) {
  const std::vector<int> id = weld_by_position(mesh);
  struct Uses {
    int forward = 0;   // runs low id → high id
    int backward = 0;  // runs high id → low id
  };
  std::map<std::pair<int, int>, Uses> edges;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = id.at(static_cast<size_t>(t[k]));
      const int b = id.at(static_cast<size_t>(t[(k + 1) % 3]));
      if (a < b) ++edges[{a, b}].forward;
      else ++edges[{b, a}].backward;
    }
  }
  ClosednessReport r;
  r.edge_count = edges.size();
  for (const auto& [key, uses] : edges) {
    if (uses.forward == 1 && uses.backward == 1) continue;
    if (r.open_edge_count == 0) {
      r.example_open_edge_a_m = mesh.vertices_m[static_cast<size_t>(key.first)];
      r.example_open_edge_b_m = mesh.vertices_m[static_cast<size_t>(key.second)];
      r.example_uses_forward = uses.forward;
      r.example_uses_backward = uses.backward;
    }
    ++r.open_edge_count;
  }
  return r;
}

MassProperties compute_mass_properties(const TargetMesh& mesh, double mass_kg) {
  const std::string who = "mass properties of '" + mesh.source_path + "'";
  if (!(mass_kg > 0.0) || !std::isfinite(mass_kg)) {
    std::ostringstream s;
    s << who << ": mass_kg = " << mass_kg << " must be finite and > 0";
    throw std::invalid_argument(s.str());
  }
  if (mesh.triangles.empty()) throw std::runtime_error(who + ": the mesh has no triangles");
  const ClosednessReport closed = check_closed(mesh);
  if (!closed.closed()) {
    std::ostringstream s;
    s << who << ": the mesh is not closed: " << closed.open_edge_count << " open edge"
      << (closed.open_edge_count == 1 ? "" : "s") << " of " << closed.edge_count
      << " (an edge must be shared by exactly two faces with opposite orientation), e.g. edge "
      << format_point(closed.example_open_edge_a_m) << " - " << format_point(closed.example_open_edge_b_m)
      << " used " << closed.example_uses_forward << "x forward and "
      << closed.example_uses_backward << "x backward";
    throw std::runtime_error(s.str());
  }

  // Reference point: the bounding-box centre, so far-from-origin meshes lose no digits.
  Vec3 lo = mesh.vertices_m.front(), hi = lo;
  for (const Vec3& v : mesh.vertices_m) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec3 r0 = 0.5 * (lo + hi);

  // Per tetrahedron (r0, a, b, c) with d = a·(b×c) (a, b, c relative to r0):
  //   ∫dV = d/6,  ∫x dV = d/24 (a+b+c),  ∫x xᵀ dV = d/120 (a aᵀ + b bᵀ + c cᵀ + s sᵀ), s = a+b+c.
  double six_volume = 0.0;
  Vec3 first_moment24 = Vec3::Zero();
  Mat3 second_moment120 = Mat3::Zero();
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Vec3 a = mesh.vertices_m[static_cast<size_t>(t[0])] - r0;
    const Vec3 b = mesh.vertices_m[static_cast<size_t>(t[1])] - r0;
    const Vec3 c = mesh.vertices_m[static_cast<size_t>(t[2])] - r0;
    const double d = a.dot(b.cross(c));
    const Vec3 s = a + b + c;
    six_volume += d;
    first_moment24 += d * s;
    second_moment120 += d * (a * a.transpose() + b * b.transpose() + c * c.transpose() +
                             s * s.transpose());
  }
  const double volume = six_volume / 6.0;
  if (!(volume > 0.0)) {
    std::ostringstream s;
    s << who << ": enclosed volume " << volume
      << " m^3 is not positive (faces wound inward: they must be counter-clockwise seen "
         "from outside)";
    throw std::runtime_error(s.str());
  }
  const Vec3 com_rel = first_moment24 / 24.0 / volume;
  // Covariance about the centre of mass (parallel-axis shift of the second moment).
  const Mat3 cov = second_moment120 / 120.0 - volume * com_rel * com_rel.transpose();
  const double density = mass_kg / volume;

  MassProperties mp;
  mp.volume_m3 = volume;
  mp.mass_kg = mass_kg;
  mp.center_of_mass_m = r0 + com_rel;
  mp.inertia_about_com_kgm2 = density * (cov.trace() * Mat3::Identity() - cov);
  mp.inertia_about_com_kgm2 =
      0.5 * (mp.inertia_about_com_kgm2 + mp.inertia_about_com_kgm2.transpose()).eval();

  Eigen::SelfAdjointEigenSolver<Mat3> eig(mp.inertia_about_com_kgm2);
  if (eig.info() != Eigen::Success)
    throw std::runtime_error(who + ": eigen-decomposition of the inertia tensor failed");
  mp.principal_moments_kgm2 = eig.eigenvalues();  // ascending
  Mat3 axes = eig.eigenvectors();
  // Deterministic signs: the largest component of the first two axes is positive, and the
  // third is their cross product, so the frame is right-handed.
  for (int k = 0; k < 2; ++k) {
    Eigen::Index i = 0;
    axes.col(k).cwiseAbs().maxCoeff(&i);
    if (axes(i, k) < 0.0) axes.col(k) = -axes.col(k);
  }
  axes.col(2) = axes.col(0).cross(axes.col(1)).normalized();
  mp.principal_axes = axes;
  return mp;
}

void move_to_principal_frame(TargetMesh& mesh, const MassProperties& mp,
                             bool order_smallest_inertia_on_z) {
  // New axes as columns in old coordinates. Ascending moments are (e0, e1, e2); with
  // z = smallest the order is (e1, e2, e0): x = middle, y = largest, a cyclic permutation,
  // so the frame stays right-handed.
  Mat3 new_axes = mp.principal_axes;
  if (order_smallest_inertia_on_z) {
    new_axes.col(0) = mp.principal_axes.col(1);
    new_axes.col(1) = mp.principal_axes.col(2);
    new_axes.col(2) = mp.principal_axes.col(0);
  }
  mesh.translate(-mp.center_of_mass_m);
  mesh.rotate(new_axes.transpose());  // coordinates in the new axes: x' = Aᵀ x
}

}  // namespace despin::geometry
