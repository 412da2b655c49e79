// Merit maps (paper §4.2, Fig. 2): what a pulse aimed at each pixel of the target, as seen
// from the laser, would do. One ray per pixel carries the whole pulse at the beam's average
// fluence over its 1/e² disc (the paper's Eq. 3 convention), so a map costs n² ray casts.
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/embree_scene.hpp"
#include "optimise/merit_expression.hpp"
#include "physics/beam.hpp"
#include "physics/material.hpp"

namespace despin::optimise {

// Row-major n×n images, index v·n + u; u (column) runs along view_frame_N.col(0) (e1), v (row)
// along e2, so for a laser on −x with z up the image is upright (e1 = −y_N, e2 = −z_N).
// Physical maps (Lx..phi, hit_B_m) are filled wherever the ray hits a front face (cos_i > 0),
// restricted or not, and are NaN elsewhere; merit and merit_filtered are NaN where not valid
// (valid_eroded for merit_filtered).
struct MeritMaps {
  int n = 0;
  double pixel_pitch_rad = 0.0;     // tan-plane pitch = angular pitch at the image centre
  double tan_half_fov = 0.0;        // image half-width in the tan plane
  Mat3 view_frame_N = Mat3::Identity();  // columns e1, e2, axis toward the target CoM
  Quat q_BN = Quat::Identity();     // attitude the map was rendered for
  Vec3 laser_position_N_m = Vec3::Zero();
  std::vector<float> Lx, Ly, Lz;    // ΔL_B per pulse [kg m²/s]
  std::vector<float> E;             // energy on the surface [J]
  std::vector<float> cos_i;
  std::vector<float> phi;           // Φ_S [J/cm²]
  std::vector<float> merit, merit_filtered;
  std::vector<uint8_t> valid, valid_eroded;  // 1 = aimable
  std::vector<Vec3> hit_B_m;

  int index(int u, int v) const { return v * n + u; }
  // Unit direction in N through the image point (u, v) (pixel centres at integer u, v).
  Vec3 direction_N(double u, double v) const;
  // Pixel coordinates of a body-frame point seen from the laser; false if behind the laser.
  bool project_B(const Vec3& r_B_m, double& u, double& v) const;
};

struct MapRenderInput {
  Quat q_BN = Quat::Identity();
  Vec3 omega_BN_B_rad_s = Vec3::Zero();
  Vec3 laser_position_N_m{-80.0, 0.0, 0.0};
  double energy_J = 0.0;  // energy that leaves the aperture
  int n = 128;
  // false: one rtcIntersect1 per pixel from the laser (the reference). true: each image row
  // in rtcIntersect16 packets started at the bounding sphere (trace::first_hits); the hit
  // distance is refined on the face's plane in double either way, so the maps agree except
  // where a ray grazes an edge (tests/unit/optimise/test_merit_map_packets.cpp).
  bool packets = false;
};

// What one ray carrying the whole pulse does (double precision; the maps hold its float copy).
struct SpotImpulse {
  bool hit = false;         // the ray hits a face
  bool front = false;       // ... from outside (cos_i > 0)
  bool irradiable = false;  // ... of an irradiable material
  Vec3 r_B_m = Vec3::Zero();
  Vec3 delta_p_B_Ns = Vec3::Zero();       // −n̂ c_m E
  Vec3 delta_L_B_kgm2_s = Vec3::Zero();   // r × Δp
  double cos_i = 0.0;
  double phi_S_J_cm2 = 0.0;  // E / (π w(t)²) · cos i, t = hit distance
  double cm_Ns_J = 0.0;
};

SpotImpulse trace_spot(const geometry::EmbreeScene& scene,
                       const physics::MaterialLibrary& materials,
                       const physics::BeamCaustic& caustic, const Vec3& origin_B_m,
                       const Vec3& dir_B, double energy_J);

// The same for a ray whose first hit is already known: face index (−1 = miss) at distance t_m.
SpotImpulse spot_at_hit(const geometry::TargetMesh& mesh,
                        const physics::MaterialLibrary& materials,
                        const physics::BeamCaustic& caustic, const Vec3& origin_B_m,
                        const Vec3& dir_B, double energy_J, int face, double t_m);

// Half-angle of the view: asin(R_bound / d) · 1.05. Throws std::invalid_argument if the laser
// is inside the target's bounding sphere.
double view_half_angle_rad(double bounding_radius_m, const Vec3& laser_position_N_m);

// Renders every map except merit_filtered / valid_eroded (those are set equal to merit /
// valid; the filters in map_filters.hpp replace them). Parallel over rows with TBB; each
// pixel is independent and the merit is evaluated afterwards in index order, so the result
// does not depend on the thread count.
void render_merit_maps(const geometry::EmbreeScene& scene,
                       const physics::MaterialLibrary& materials,
                       const physics::BeamCaustic& caustic, const MeritExpression& merit,
                       const MapRenderInput& in, MeritMaps& out);

}  // namespace despin::optimise
