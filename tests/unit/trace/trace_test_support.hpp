// Analytic targets, materials and reference integrals for the tracer tests. Everything is
// built in code so the tests depend on no mesh or material file.
#pragma once

#include <functional>
#include <cstdio>
#include <memory>
#include <string>
#include <stdexcept>
#include <vector>

#include "geometry/target_mesh.hpp"
#include "physics/beam.hpp"
#include "physics/coupling.hpp"
#include "physics/material.hpp"

namespace despin::trace::test {

// A measured figure for RecordProperty (shown in the XML report).
inline std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", x);
  return buf;
}

inline constexpr int kAluminium = 0;
inline constexpr int kRestricted = 1;

inline physics::PulseSpec paper_pulse() { return {1064e-9, 8e-9}; }

// Aluminium per docs/physics.md: Φ_th 1.54 J/cm², peak 23 µN·s/J at 6.5 J/cm², c = 0.56.
inline std::shared_ptr<const physics::PaperFitCoupling> aluminium_coupling() {
  physics::PaperFitParams p;
  p.threshold_J_cm2 = 1.54;
  p.c = 0.56;
  p.atomic_mass_u = 26.9815;
  p.a_J_cm2 = physics::PaperFitCoupling::a_for_peak(6.5, 1.54, 0.56);
  p.b = 1.0;
  p.b = physics::PaperFitCoupling::b_for_peak_value(p, 6.5, 23e-6, paper_pulse());
  return std::make_shared<physics::PaperFitCoupling>(p);
}

// A restricted (irradiable: false) material with a different, lower-threshold response.
inline std::shared_ptr<const physics::PaperFitCoupling> restricted_coupling() {
  physics::PaperFitParams p;
  p.threshold_J_cm2 = 0.8;
  p.c = 0.5;
  p.atomic_mass_u = 12.011;
  p.a_J_cm2 = physics::PaperFitCoupling::a_for_peak(3.0, 0.8, 0.5);
  p.b = 1.0;
  p.b = physics::PaperFitCoupling::b_for_peak_value(p, 3.0, 40e-6, paper_pulse());
  return std::make_shared<physics::PaperFitCoupling>(p);
}

inline physics::MaterialLibrary test_library() {
  physics::MaterialLibrary lib;
  lib.add({"aluminium", true, aluminium_coupling(), "test: docs/physics.md fit"});
  lib.add({"restricted", false, restricted_coupling(), "test: made-up restricted surface"});
  return lib;
}

inline void add_quad(geometry::TargetMesh& m, int a, int b, int c, int d, int material) {
  m.triangles.emplace_back(a, b, c);
  m.triangles.emplace_back(a, c, d);
  m.face_material.push_back(material);
  m.face_material.push_back(material);
}

// Closed axis-aligned box [lo, hi], outward counter-clockwise faces.
inline geometry::TargetMesh make_box(const Vec3& lo, const Vec3& hi, int material) {
  geometry::TargetMesh m;
  m.source_path = "<test box>";
  m.material_names = {"aluminium", "restricted"};
  for (int i = 0; i < 8; ++i) {
    m.vertices_m.emplace_back((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                              (i & 4) ? hi.z() : lo.z());
  }
  // Vertex index bits: x = 1, y = 2, z = 4.
  add_quad(m, 0, 4, 6, 2, material);  // −x
  add_quad(m, 1, 3, 7, 5, material);  // +x
  add_quad(m, 0, 1, 5, 4, material);  // −y
  add_quad(m, 2, 6, 7, 3, material);  // +y
  add_quad(m, 0, 2, 3, 1, material);  // −z
  add_quad(m, 4, 5, 7, 6, material);  // +z
  const Vec3 centre = 0.5 * (lo + hi);
  for (int f = 0; f < static_cast<int>(m.triangles.size()); ++f) {
    if (m.face_normal(f).dot(m.face_centroid_m(f) - centre) <= 0.0)
      throw std::logic_error("make_box: inward face");
  }
  return m;
}

// The 1 m square, 10 mm thick aluminium plate with its front face on x = 0 facing −x.
inline geometry::TargetMesh make_plate(int material = kAluminium) {
  return make_box(Vec3(0.0, -0.5, -0.5), Vec3(0.01, 0.5, 0.5), material);
}

// Icosphere of radius R: the icosahedron subdivided `levels` times, vertices on the sphere.
geometry::TargetMesh make_icosphere(double radius_m, int levels, int material);

// Reference: ∫_0^{4w} g(Φ(r)) Φ(r) 2πr dr for the Gaussian Φ(r) = 2E/(πw²) exp(−2r²/w²)
// [J/m²], by composite Simpson with `intervals` intervals. g takes Φ in J/m².
double gaussian_integral(double energy_J, double w_m, const std::function<double(double)>& g,
                         int intervals = 20000);

// w(z) = w0 √(1 + ((z − z_f)/z_R)²), z_R = π w0² / (M² λ), written out independently.
double gaussian_radius_m(const physics::BeamConfig& b, double z_m);

// The reference beam (docs/physics.md): 420 mJ, 1064 nm, 8 ns, w0 1.43 mm at 80 m, R_ap 100 mm.
inline physics::BeamConfig paper_beam(double focus_m = 80.0, int rays = 20000) {
  physics::BeamConfig b;
  b.focus_distance_m = focus_m;
  b.rays_per_pulse = rays;
  return b;
}

}  // namespace despin::trace::test
