// Beam caustic, intensity profiles, aperture clipping and the ray bundle (docs/physics.md).
//
// Beam frame: origin at the laser exit aperture, +z along the nominal propagation direction,
// z = distance from the aperture. The caustic is w(z) = w0 √(1 + ((z − z_f)/z_R)²),
// z_R = π w0² / (M² λ). Every profile is self-similar: Φ(x, y, z) = E / w(z)² · f(x/w, y/w),
// with ∫∫ f dξ dη = 1 for the unclipped profile.
//
// Ray bundle: straight skew rays on the caustic hyperboloid. A ray through the normalised
// waist point ξ0 = p0 / w0 has, at depth z, position p(z) = p0 + ((z − z_f)/z_R) · R90 p0,
// so |p(z)| = |p0| · w(z)/w0 exactly: the bundle reproduces w(z) at every depth. Rays sample
// the normalised disc ρ ≤ rho_max with equal area (sunflower lattice); each carries the energy
// E_ray = E · f(ξ) · dA_ξ, renormalised so the unclipped rays sum to E exactly. Rays whose
// aperture-plane position lies outside R_ap are clipped (their energy reported, not traced).
//
// Note: away from the waist the skew-ray pattern is the waist pattern rotated by
// atan((z − z_f)/z_R) about the axis. Gaussian, top-hat and super-Gaussian profiles are
// axisymmetric, so nothing changes; a non-axisymmetric tabulated profile is reproduced exactly
// at the focus and rotated elsewhere (radial aperture clipping is unaffected), while
// BeamCaustic::fluence_J_m2 describes it unrotated.
#pragma once

#include <cstdint>
#include <vector>

#include "physics/units.hpp"

namespace despin::physics {

enum class ProfileKind { kGaussian, kTopHat, kSuperGaussian, kTabulated };

// How the bundle's rays are placed on the normalised waist disc (beam_sampling.hpp).
//   kEqualArea:   sunflower lattice, every ray the same area (today's, the reference);
//                 most rays sit in the Gaussian's faint wings.
//   kEqualEnergy: the same lattice warped radially so every ray of an axisymmetric profile
//                 carries the same energy; 8 000 of them reach the impulse and energy
//                 accuracy of 20 000 equal-area rays on DMSP (tests/unit/cycle,
//                 docs/performance.md).
enum class RaySampling { kEqualArea, kEqualEnergy };

// Tabulated 2D profile: relative fluence on a regular grid over the normalised plane
// ξ, η ∈ [−half_extent, +half_extent] (units of w), row-major, `nx` × `ny` values ≥ 0.
// Bilinear interpolation inside, zero outside. Normalised numerically.
struct TabulatedProfile {
  int nx = 0;
  int ny = 0;
  double half_extent = 2.0;
  std::vector<double> values;  // ny rows of nx values; values[iy * nx + ix]
};

struct BeamConfig {
  double wavelength_m = 1064e-9;
  double pulse_energy_J = 0.42;
  double pulse_length_s = 8e-9;
  double m2 = 1.0;                 // beam quality factor M² ≥ 1
  double waist_radius_m = 1.43e-3; // w0 (1/e² radius at focus)
  double focus_distance_m = 80.0;  // z_f, from the aperture
  double aperture_radius_m = 0.1;  // R_ap
  ProfileKind profile = ProfileKind::kGaussian;
  double super_gaussian_order = 4.0;  // n, for kSuperGaussian: f ∝ exp(−2 ρ^n)
  TabulatedProfile table;             // for kTabulated
  int rays_per_pulse = 20000;
  RaySampling sampling = RaySampling::kEqualArea;
};

// Throws std::invalid_argument naming the field and its allowed range.
void validate(const BeamConfig& cfg);

// The caustic and the profile shape; cheap to copy.
class BeamCaustic {
 public:
  explicit BeamCaustic(const BeamConfig& cfg);
  double rayleigh_range_m() const { return z_R_m_; }
  double radius_at_m(double z_m) const;                 // w(z)
  double divergence_half_angle_rad() const;              // θ = M² λ / (π w0)
  // Normalised profile f(ξ, η) (∫∫ f = 1 over the plane).
  double shape(double xi, double eta) const;
  // Fluence of the unclipped beam at transverse offset (x, y) and depth z [J/m²].
  double fluence_J_m2(double x_m, double y_m, double z_m) const;
  double peak_fluence_J_m2(double z_m) const { return fluence_J_m2(0.0, 0.0, z_m); }
  // Fraction of the unclipped energy outside the aperture radius at z = 0 (exact for the
  // Gaussian: exp(−2 R²/w(0)²); numerical for the other profiles).
  double clipped_fraction() const;
  const BeamConfig& config() const { return cfg_; }

 private:
  BeamConfig cfg_;
  double z_R_m_ = 0.0;
  double shape_norm_ = 1.0;  // 1 / ∫∫ raw shape
};

// One ray in the beam frame. Position at depth z: (xi0 + s·(−eta0), eta0 + s·xi0) · w0 ... use
// position_at_m(); `energy_J` is constant along the ray.
struct BeamRay {
  double xi0 = 0.0;    // normalised waist coordinates ξ0, η0 (units of w)
  double eta0 = 0.0;
  double energy_J = 0.0;
  double area_norm = 0.0;  // normalised area element dA_ξ it represents (units of w²)
};

class RayBundle {
 public:
  // Builds the sunflower bundle for `cfg` (rays_per_pulse rays before clipping).
  explicit RayBundle(const BeamConfig& cfg);

  const BeamCaustic& caustic() const { return caustic_; }
  const std::vector<BeamRay>& rays() const { return rays_; }  // rays that pass the aperture
  double energy_fired_J() const { return energy_fired_J_; }     // = cfg.pulse_energy_J
  double energy_clipped_J() const { return energy_clipped_J_; }

  // Transverse position (x, y) [m] of a ray at depth z [m] in the beam frame.
  Eigen::Vector2d position_at_m(const BeamRay& ray, double z_m) const;
  // Beam-frame origin (at z = 0) and unit direction of a ray.
  void origin_and_direction(const BeamRay& ray, Vec3& origin_m, Vec3& dir) const;
  // Local fluence Φ_L a ray represents at depth z: E_ray / dA(z), dA(z) = area_norm·w(z)² [J/m²].
  double fluence_at_J_m2(const BeamRay& ray, double z_m) const;

 private:
  BeamCaustic caustic_;
  std::vector<BeamRay> rays_;
  double energy_fired_J_ = 0.0;
  double energy_clipped_J_ = 0.0;
};

// Orthonormal beam frame in N for an aim direction: columns (e1, e2, aim).
// Deterministic: e1 = normalise(aim × ẑ_N) unless aim ∥ ẑ_N, then aim × x̂_N.
Mat3 beam_frame_N(const Vec3& aim_dir_N);

}  // namespace despin::physics
