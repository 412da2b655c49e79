#include "trace_test_support.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace despin::trace::test {

geometry::TargetMesh make_icosphere(double radius_m, int levels, int material) {
  geometry::TargetMesh m;
  m.source_path = "<test icosphere>";
  m.material_names = {"aluminium", "restricted"};
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  const double base[12][3] = {{-1, phi, 0}, {1, phi, 0},  {-1, -phi, 0}, {1, -phi, 0},
                              {0, -1, phi}, {0, 1, phi},  {0, -1, -phi}, {0, 1, -phi},
                              {phi, 0, -1}, {phi, 0, 1},  {-phi, 0, -1}, {-phi, 0, 1}};
  for (const auto& v : base) m.vertices_m.push_back(Vec3(v[0], v[1], v[2]).normalized());
  std::vector<Eigen::Vector3i> tris = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoint;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = midpoint.find(key);
      if (it != midpoint.end()) return it->second;
      m.vertices_m.push_back((m.vertices_m[a] + m.vertices_m[b]).normalized());
      const int idx = static_cast<int>(m.vertices_m.size()) - 1;
      midpoint.emplace(key, idx);
      return idx;
    };
    std::vector<Eigen::Vector3i> next;
    for (const auto& t : tris) {
      const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
      next.emplace_back(t[0], ab, ca);
      next.emplace_back(t[1], bc, ab);
      next.emplace_back(t[2], ca, bc);
      next.emplace_back(ab, bc, ca);
    }
    tris = std::move(next);
  }
  for (auto& v : m.vertices_m) v *= radius_m;
  m.triangles = tris;
  m.face_material.assign(tris.size(), material);
  for (int f = 0; f < static_cast<int>(m.triangles.size()); ++f) {
    if (m.face_normal(f).dot(m.face_centroid_m(f)) <= 0.0)
      throw std::logic_error("make_icosphere: inward face");
  }
  return m;
}

double gaussian_integral(double energy_J, double w_m, const std::function<double(double)>& g,
                         int intervals) {
  const double kPi = 3.14159265358979323846;
  const double peak = 2.0 * energy_J / (kPi * w_m * w_m);
  auto integrand = [&](double r) {
    const double phi = peak * std::exp(-2.0 * r * r / (w_m * w_m));
    return g(phi) * phi * 2.0 * kPi * r;
  };
  const double a = 0.0, b = 4.0 * w_m;
  const double h = (b - a) / intervals;
  double s = integrand(a) + integrand(b);
  for (int i = 1; i < intervals; ++i) s += (i % 2 ? 4.0 : 2.0) * integrand(a + i * h);
  return s * h / 3.0;
}

double gaussian_radius_m(const physics::BeamConfig& b, double z_m) {
  const double kPi = 3.14159265358979323846;
  const double zR = kPi * b.waist_radius_m * b.waist_radius_m / (b.m2 * b.wavelength_m);
  const double s = (z_m - b.focus_distance_m) / zR;
  return b.waist_radius_m * std::sqrt(1.0 + s * s);
}

}  // namespace despin::trace::test
