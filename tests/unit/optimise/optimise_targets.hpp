// Code-built targets, materials and beam for the optimiser tests (no mesh or material file).
#pragma once

#include <memory>
#include <stdexcept>

#include "geometry/target_mesh.hpp"
#include "physics/beam.hpp"
#include "physics/coupling.hpp"
#include "physics/material.hpp"

namespace despin::optimise::test {

inline constexpr int kAl = 0;
inline constexpr int kNoGo = 1;  // irradiable: false

// Aluminium as in docs/physics.md: Φ_th 1.54 J/cm², peak 23 µN·s/J at 6.5 J/cm², c = 0.56.
inline std::shared_ptr<const physics::CouplingModel> aluminium() {
  const physics::PulseSpec pulse{1064e-9, 8e-9};
  physics::PaperFitParams p;
  p.a_J_cm2 = physics::PaperFitCoupling::a_for_peak(6.5, p.threshold_J_cm2, p.c);
  p.b = 1.0;
  p.b = physics::PaperFitCoupling::b_for_peak_value(p, 6.5, 23e-6, pulse);
  return std::make_shared<physics::PaperFitCoupling>(p);
}

inline physics::MaterialLibrary library() {
  physics::MaterialLibrary lib;
  lib.add({"aluminium", true, aluminium(), "optimiser test: docs/physics.md fit"});
  lib.add({"solar_cell", false, aluminium(), "optimiser test: restricted surface"});
  return lib;
}

// Appends the rectangle centre ± a ± b (a ⟂ b) as two triangles whose outward normal is
// along `outward` (the winding is chosen to match).
inline void add_rect(geometry::TargetMesh& m, const Vec3& centre, const Vec3& a, const Vec3& b,
                     const Vec3& outward, int material) {
  const int i = static_cast<int>(m.vertices_m.size());
  m.vertices_m.push_back(centre - a - b);
  m.vertices_m.push_back(centre + a - b);
  m.vertices_m.push_back(centre + a + b);
  m.vertices_m.push_back(centre - a + b);
  const bool ccw = a.cross(b).dot(outward) > 0.0;
  if (ccw) {
    m.triangles.emplace_back(i, i + 1, i + 2);
    m.triangles.emplace_back(i, i + 2, i + 3);
  } else {
    m.triangles.emplace_back(i, i + 2, i + 1);
    m.triangles.emplace_back(i, i + 3, i + 2);
  }
  m.face_material.push_back(material);
  m.face_material.push_back(material);
}

inline geometry::TargetMesh empty_mesh(const char* name) {
  geometry::TargetMesh m;
  m.source_path = name;
  m.material_names = {"aluminium", "solar_cell"};
  return m;
}

// A plate in x = 0, |y| ≤ hy, |z| ≤ hz, facing −x (toward a laser on −x); `outward_x` = +1
// turns it around. With `restricted_centre_third`, the strip |y| < hy/3 is restricted.
inline geometry::TargetMesh plate(double hy, double hz, bool restricted_centre_third = false,
                                  double outward_x = -1.0) {
  geometry::TargetMesh m = empty_mesh("<test plate>");
  const Vec3 n(outward_x, 0.0, 0.0);
  const Vec3 b(0.0, 0.0, hz);
  if (!restricted_centre_third) {
    add_rect(m, Vec3::Zero(), Vec3(0.0, hy, 0.0), b, n, kAl);
  } else {
    const double s = hy / 3.0;
    add_rect(m, Vec3(0.0, -2.0 * s, 0.0), Vec3(0.0, s, 0.0), b, n, kAl);
    add_rect(m, Vec3::Zero(), Vec3(0.0, s, 0.0), b, n, kNoGo);
    add_rect(m, Vec3(0.0, 2.0 * s, 0.0), Vec3(0.0, s, 0.0), b, n, kAl);
  }
  return m;
}

// Closed box |x| ≤ h.x, |y| ≤ h.y, |z| ≤ h.z, all aluminium (or `material`).
inline geometry::TargetMesh box(const Vec3& h, int material = kAl) {
  geometry::TargetMesh m = empty_mesh("<test box>");
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 e = Vec3::Unit(axis);
    const Vec3 a = Vec3::Unit((axis + 1) % 3) * h((axis + 1) % 3);
    const Vec3 b = Vec3::Unit((axis + 2) % 3) * h((axis + 2) % 3);
    for (double sgn : {-1.0, 1.0}) add_rect(m, sgn * h(axis) * e, a, b, sgn * e, material);
  }
  for (int f = 0; f < static_cast<int>(m.triangles.size()); ++f) {
    if (m.face_normal(f).dot(m.face_centroid_m(f)) <= 0.0) {
      throw std::logic_error("box: inward face");
    }
  }
  return m;
}

// The reference beam (docs/physics.md) (420 mJ, 1064 nm, 8 ns, w0 1.43 mm focused at 80 m, R_ap 100 mm)
// with fewer rays, to keep the tests fast.
inline physics::BeamConfig beam(int rays = 4000) {
  physics::BeamConfig b;
  b.rays_per_pulse = rays;
  return b;
}

}  // namespace despin::optimise::test
