// Primitive solids. Faces are oriented outward by testing against the (convex) solid's centre.
#include "geometry/primitives.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace despin::geometry {

TargetMesh make_box_mesh(const Vec3& size_m, int material) {
  TargetMesh m;
  m.source_path = "box";
  for (int i = 0; i < 8; ++i)
    m.vertices_m.emplace_back((i & 1 ? 0.5 : -0.5) * size_m.x(), (i & 2 ? 0.5 : -0.5) * size_m.y(),
                              (i & 4 ? 0.5 : -0.5) * size_m.z());
  // Quads counter-clockwise seen from outside (vertex bit 0 = +x, bit 1 = +y, bit 2 = +z):
  // −z, +z, −y, +y, −x, +x.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  m.face_material.assign(m.triangles.size(), material);
  return m;
}

TargetMesh make_icosphere_mesh(int subdivisions, double radius_m, int material) {
  if (subdivisions < 0 || subdivisions > 7 || !(radius_m > 0.0))
    throw std::invalid_argument("make_icosphere_mesh: subdivisions " + std::to_string(subdivisions) +
                                " must be in [0, 7] and radius_m " + std::to_string(radius_m) +
                                " > 0");
  TargetMesh m;
  m.source_path = "icosphere";
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;  // golden ratio
  const double base[12][3] = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0},
                              {0, -1, p}, {0, 1, p}, {0, -1, -p}, {0, 1, -p},
                              {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  for (const auto& v : base) m.vertices_m.push_back(Vec3(v[0], v[1], v[2]).normalized());
  std::vector<Eigen::Vector3i> faces = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<int, int>, int> mid;  // edge → its midpoint vertex (shared by 2 faces)
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      if (auto it = mid.find(key); it != mid.end()) return it->second;
      m.vertices_m.push_back((m.vertices_m[static_cast<size_t>(a)] +
                              m.vertices_m[static_cast<size_t>(b)]).normalized());
      const int id = static_cast<int>(m.vertices_m.size()) - 1;
      mid.emplace(key, id);
      return id;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& f : faces) {
      const int ab = midpoint(f[0], f[1]), bc = midpoint(f[1], f[2]), ca = midpoint(f[2], f[0]);
      next.emplace_back(f[0], ab, ca);
      next.emplace_back(f[1], bc, ab);
      next.emplace_back(f[2], ca, bc);
      next.emplace_back(ab, bc, ca);
    }
    faces = std::move(next);
  }
  for (Vec3& v : m.vertices_m) v *= radius_m;
  m.triangles = std::move(faces);
  m.face_material.assign(m.triangles.size(), material);
  return m;
}

namespace {

// Adds triangles of one convex solid, each oriented so its normal points away from `centre`.
class SolidWriter {
 public:
  SolidWriter(TargetMesh& mesh, const Vec3& centre) : mesh_(mesh), centre_(centre) {}
  int vertex(const Vec3& p) {
    const auto [it, inserted] =
        index_.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(mesh_.vertices_m.size()));
    if (inserted) mesh_.vertices_m.push_back(p);
    return it->second;
  }
  void triangle(const Vec3& a, const Vec3& b, const Vec3& c, int material) {
    Eigen::Vector3i t(vertex(a), vertex(b), vertex(c));
    const Vec3 n = (b - a).cross(c - a);
    if (n.dot((a + b + c) / 3.0 - centre_) < 0.0) std::swap(t[1], t[2]);
    mesh_.triangles.push_back(t);
    mesh_.face_material.push_back(material);
  }
  void quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, int material) {
    triangle(a, b, c, material);
    triangle(a, c, d, material);
  }

 private:
  TargetMesh& mesh_;
  Vec3 centre_;
  std::map<std::array<double, 3>, int> index_;
};

}  // namespace

void append_prism(TargetMesh& mesh, const PrismSpec& s) {
  const size_t n = s.polygon_m.size();
  const double w = s.strip_width_m;
  if (n < 3 || s.side_material.size() != n || !(s.z1_m > s.z0_m) || w < 0.0)
    throw std::invalid_argument("append_prism: need >= 3 polygon vertices, one side material "
                                "per side, z1 > z0 and strip_width >= 0");
  const double height = s.z1_m - s.z0_m;
  Eigen::Vector2d c2 = Eigen::Vector2d::Zero();
  for (const auto& p : s.polygon_m) c2 += p;
  c2 /= static_cast<double>(n);
  auto P = [&](size_t i) { return s.polygon_m[i % n]; };
  std::vector<Eigen::Vector2d> tangent(n), inward(n);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d d = P(i + 1) - P(i);
    if (d.norm() <= 2.0 * w || d.norm() == 0.0)
      throw std::invalid_argument("append_prism: side " + std::to_string(i) +
                                  " is not longer than two strip widths");
    tangent[i] = d.normalized();
    inward[i] = Eigen::Vector2d(-tangent[i].y(), tangent[i].x());  // CCW polygon: left = in
    if (inward[i].dot(c2 - P(i)) <= 0.0)
      throw std::invalid_argument("append_prism: polygon is not convex and counter-clockwise");
  }
  if (height <= 2.0 * w) throw std::invalid_argument("append_prism: prism not taller than two strips");

  SolidWriter out(mesh, Vec3(c2.x(), c2.y(), 0.5 * (s.z0_m + s.z1_m)));
  auto at = [](const Eigen::Vector2d& p, double z) { return Vec3(p.x(), p.y(), z); };

  if (w == 0.0) {
    for (size_t i = 0; i < n; ++i)
      out.quad(at(P(i), s.z0_m), at(P(i + 1), s.z0_m), at(P(i + 1), s.z1_m), at(P(i), s.z1_m),
               s.side_material[i]);
    for (const double z : {s.z0_m, s.z1_m})
      for (size_t i = 0; i < n; ++i) out.triangle(at(c2, z), at(P(i), z), at(P(i + 1), z), s.cap_material);
    return;
  }

  // Break points computed once so that shared vertices are bit-identical.
  const double zs[4] = {s.z0_m, s.z0_m + w, s.z1_m - w, s.z1_m};
  std::vector<std::array<Eigen::Vector2d, 4>> us(n);  // per side: P_i, A_i, B_i, P_{i+1}
  for (size_t i = 0; i < n; ++i)
    us[i] = {P(i), P(i) + w * tangent[i], P(i + 1) - w * tangent[i], P(i + 1)};
  for (size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        out.quad(at(us[i][a], zs[b]), at(us[i][a + 1], zs[b]), at(us[i][a + 1], zs[b + 1]),
                 at(us[i][a], zs[b + 1]), a == 1 && b == 1 ? s.side_material[i] : s.strip_material);
  // Caps: inner polygon inset by w (mitred corners), ring of strips around it.
  std::vector<Eigen::Vector2d> Q(n);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = inward[(i + n - 1) % n];
    const Eigen::Vector2d& b = inward[i];
    Q[i] = P(i) + w * (a + b) / (1.0 + a.dot(b));
  }
  for (const double z : {s.z0_m, s.z1_m}) {
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& q0 = Q[i];
      const Eigen::Vector2d& q1 = Q[(i + 1) % n];
      out.triangle(at(q0, z), at(us[i][0], z), at(us[i][1], z), s.strip_material);
      out.triangle(at(q0, z), at(us[i][1], z), at(us[i][2], z), s.strip_material);
      out.triangle(at(q0, z), at(us[i][2], z), at(q1, z), s.strip_material);
      out.triangle(at(q1, z), at(us[i][2], z), at(us[i][3], z), s.strip_material);
    }
    Eigen::Vector2d qc = Eigen::Vector2d::Zero();
    for (const auto& q : Q) qc += q;
    qc /= static_cast<double>(n);
    for (size_t i = 0; i < n; ++i) out.triangle(at(qc, z), at(Q[i], z), at(Q[(i + 1) % n], z), s.cap_material);
  }
}

}  // namespace despin::geometry
