// Beam caustic, profiles, aperture clipping and the skew-ray bundle.
#include <gtest/gtest.h>

#include <cmath>

#include "expect_throw.hpp"
#include "physics/beam.hpp"

namespace despin::physics {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The paper's laser: 420 mJ, 1064 nm, w0 1.43 mm focused at 80 m; aperture made huge so
// nothing is clipped unless a test says otherwise.
BeamConfig paper_beam() {
  BeamConfig c;
  c.aperture_radius_m = 50.0;
  c.rays_per_pulse = 20000;
  return c;
}

double bundle_energy(const RayBundle& b) {
  double e = 0.0;
  for (const BeamRay& r : b.rays()) e += r.energy_J;
  return e;
}

// √(2⟨r²⟩), energy-weighted, of the ray positions at depth z: equals w(z) for a Gaussian.
double rms_radius(const RayBundle& b, double z) {
  double e = 0.0, er2 = 0.0;
  for (const BeamRay& r : b.rays()) {
    e += r.energy_J;
    er2 += r.energy_J * b.position_at_m(r, z).squaredNorm();
  }
  return std::sqrt(2.0 * er2 / e);
}

TEST(BeamCaustic, RayleighRangeAndDivergence) {
  const BeamCaustic c(paper_beam());
  const double zr = kPi * 1.43e-3 * 1.43e-3 / 1064e-9;
  EXPECT_NEAR(c.rayleigh_range_m(), zr, 1e-12 * zr);
  EXPECT_NEAR(c.radius_at_m(80.0), 1.43e-3, 1e-15);
  EXPECT_NEAR(c.radius_at_m(80.0 + zr), 1.43e-3 * std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(c.divergence_half_angle_rad(), 1064e-9 / (kPi * 1.43e-3), 1e-15);
  // Gaussian peak fluence 2E/(π w²).
  EXPECT_NEAR(c.peak_fluence_J_m2(80.0), 2 * 0.42 / (kPi * 1.43e-3 * 1.43e-3), 1e-6);
}

TEST(RayBundle, UnclippedGaussianCarriesThePulseEnergy) {
  const RayBundle b(paper_beam());
  EXPECT_EQ(b.energy_fired_J(), 0.42);
  EXPECT_EQ(b.energy_clipped_J(), 0.0);
  EXPECT_EQ(static_cast<int>(b.rays().size()), 20000);
  EXPECT_NEAR(bundle_energy(b), 0.42, 0.42 * 1e-9);
}

TEST(RayBundle, GaussianRmsRadiusFollowsCausticAtEveryDepth) {
  const RayBundle b(paper_beam());
  const double zf = 80.0, zr = b.caustic().rayleigh_range_m();
  for (double z : {0.0, zf - zr, zf, zf + 3 * zr}) {
    const double w = b.caustic().radius_at_m(z);
    EXPECT_NEAR(rms_radius(b, z) / w, 1.0, 0.01) << "z = " << z;
  }
}

TEST(RayBundle, SkewRaysAreStraightAndStayOnTheHyperboloid) {
  const RayBundle b(paper_beam());
  const BeamCaustic& c = b.caustic();
  for (size_t i : {size_t{0}, size_t{777}, size_t{19999}}) {
    const BeamRay& r = b.rays()[i];
    const double rho0 = std::hypot(r.xi0, r.eta0);
    Vec3 o, d;
    b.origin_and_direction(r, o, d);
    EXPECT_EQ(o.z(), 0.0);
    EXPECT_NEAR(d.norm(), 1.0, 1e-15);
    for (double z : {0.0, 40.0, 80.0, 95.0}) {
      const Eigen::Vector2d p = b.position_at_m(r, z);
      EXPECT_NEAR(p.norm(), rho0 * c.radius_at_m(z), 1e-12 * c.radius_at_m(0.0));
      const Vec3 along = o + (z / d.z()) * d;  // the straight line reaches the same point
      EXPECT_NEAR(along.x(), p.x(), 1e-12);
      EXPECT_NEAR(along.y(), p.y(), 1e-12);
    }
  }
}

TEST(RayBundle, GaussianClippingMatchesClosedForm) {
  BeamConfig cfg = paper_beam();
  const double w_ap = BeamCaustic(cfg).radius_at_m(0.0);
  for (double k : {1.0, 0.7}) {
    cfg.aperture_radius_m = k * w_ap;
    const RayBundle b(cfg);
    const double expect = std::exp(-2.0 * k * k);
    EXPECT_NEAR(b.caustic().clipped_fraction() / expect, 1.0, 1e-12);
    EXPECT_NEAR(b.energy_clipped_J() / 0.42 / expect, 1.0, 0.01) << "R = " << k << " w(0)";
    EXPECT_NEAR(bundle_energy(b) + b.energy_clipped_J(), 0.42, 0.42 * 1e-9);
  }
}

TEST(RayBundle, CentralRayFluenceIsGaussianPeak) {
  const RayBundle b(paper_beam());
  const BeamRay& r = b.rays().front();  // sunflower index 0: closest to the axis
  for (double z : {0.0, 80.0, 90.0}) {
    const double w = b.caustic().radius_at_m(z);
    EXPECT_NEAR(b.fluence_at_J_m2(r, z) / (2 * 0.42 / (kPi * w * w)), 1.0, 0.01) << "z = " << z;
  }
}

TEST(RayBundle, TopHatAndSuperGaussianCarryThePulseEnergy) {
  BeamConfig cfg = paper_beam();
  cfg.profile = ProfileKind::kTopHat;
  const RayBundle th(cfg);
  EXPECT_NEAR(bundle_energy(th), 0.42, 0.42 * 1e-9);
  // Uniform disc of radius w: fluence E/(π w²) everywhere inside.
  const double w = th.caustic().radius_at_m(80.0);
  EXPECT_NEAR(th.fluence_at_J_m2(th.rays()[123], 80.0), 0.42 / (kPi * w * w), 1e-9 * 0.42 / (w * w));
  cfg.profile = ProfileKind::kSuperGaussian;
  cfg.super_gaussian_order = 6.0;
  const RayBundle sg(cfg);
  EXPECT_NEAR(bundle_energy(sg), 0.42, 0.42 * 1e-9);
}

TEST(BeamCaustic, TopHatAndSuperGaussianClipping) {
  BeamConfig cfg = paper_beam();
  cfg.profile = ProfileKind::kTopHat;
  const double w_ap = BeamCaustic(cfg).radius_at_m(0.0);
  cfg.aperture_radius_m = 0.5 * w_ap;  // a disc of half the radius passes a quarter
  const RayBundle th(cfg);
  EXPECT_NEAR(th.caustic().clipped_fraction(), 0.75, 1e-12);
  EXPECT_NEAR(th.energy_clipped_J() / 0.42, 0.75, 0.0075);

  // Super-Gaussian of order 2 is the Gaussian: the numerical integral meets the closed form.
  cfg.profile = ProfileKind::kSuperGaussian;
  cfg.super_gaussian_order = 2.0;
  cfg.aperture_radius_m = 0.7 * w_ap;
  const BeamCaustic sg2(cfg);
  EXPECT_NEAR(sg2.clipped_fraction(), std::exp(-2.0 * 0.49), 1e-9);
  EXPECT_NEAR(sg2.shape(0.3, 0.4), 2.0 / kPi * std::exp(-0.5), 1e-12);

  // Order 8: outside fraction of exp(−2ρ⁸) at ρ = 1 is ∫₁^∞ e^{−2ρ⁸} 2πρ dρ · norm; the bundle
  // and the radial quadrature must agree.
  cfg.super_gaussian_order = 8.0;
  cfg.aperture_radius_m = w_ap;
  const RayBundle sg8(cfg);
  EXPECT_NEAR(sg8.energy_clipped_J() / 0.42 / sg8.caustic().clipped_fraction(), 1.0, 0.01);
}

TEST(BeamCaustic, TabulatedGaussianIsNormalisedNumerically) {
  BeamConfig cfg = paper_beam();
  cfg.profile = ProfileKind::kTabulated;
  TabulatedProfile& t = cfg.table;
  t.nx = t.ny = 101;
  t.half_extent = 2.5;
  t.values.resize(101 * 101);
  for (int iy = 0; iy < 101; ++iy)
    for (int ix = 0; ix < 101; ++ix) {
      const double x = -2.5 + 0.05 * ix, y = -2.5 + 0.05 * iy;
      t.values[static_cast<size_t>(iy * 101 + ix)] = 7.0 * std::exp(-2.0 * (x * x + y * y));
    }
  const double w_ap = BeamCaustic(cfg).radius_at_m(0.0);
  cfg.aperture_radius_m = w_ap;
  const RayBundle b(cfg);
  // The scale factor 7 is normalised away: the centre is the Gaussian peak 2/π.
  EXPECT_NEAR(b.caustic().shape(0.0, 0.0) / (2.0 / kPi), 1.0, 0.01);
  EXPECT_NEAR(b.caustic().clipped_fraction() / std::exp(-2.0), 1.0, 0.01);
  EXPECT_NEAR(b.energy_clipped_J() / 0.42 / std::exp(-2.0), 1.0, 0.01);
  EXPECT_NEAR(bundle_energy(b) + b.energy_clipped_J(), 0.42, 0.42 * 1e-9);
}

TEST(BeamConfigValidation, RejectsOutOfRangeFieldsByName) {
  BeamConfig c = paper_beam();
  c.m2 = 0.9;
  DESPIN_EXPECT_THROW_MSG(validate(c), std::invalid_argument, "m2");
  c = paper_beam();
  c.waist_radius_m = 0.0;
  DESPIN_EXPECT_THROW_MSG(validate(c), std::invalid_argument, "waist_radius_m");
  c = paper_beam();
  c.wavelength_m = std::nan("");
  DESPIN_EXPECT_THROW_MSG(validate(c), std::invalid_argument, "wavelength_m");
  c = paper_beam();
  c.rays_per_pulse = 50;
  DESPIN_EXPECT_THROW_MSG(validate(c), std::invalid_argument, "rays_per_pulse");
  c = paper_beam();
  c.focus_distance_m = -1.0;
  DESPIN_EXPECT_THROW_MSG(validate(c), std::invalid_argument, "focus_distance_m");
  c = paper_beam();
  c.aperture_radius_m = 0.0;
  DESPIN_EXPECT_THROW_MSG(validate(c), std::invalid_argument, "aperture_radius_m");
  c = paper_beam();
  c.pulse_energy_J = -0.1;
  DESPIN_EXPECT_THROW_MSG(RayBundle{c}, std::invalid_argument, "pulse_energy_J");
  c = paper_beam();
  c.profile = ProfileKind::kSuperGaussian;
  c.super_gaussian_order = 1.5;
  DESPIN_EXPECT_THROW_MSG(validate(c), std::invalid_argument, "super_gaussian_order");
  c = paper_beam();
  c.profile = ProfileKind::kTabulated;
  c.table.nx = c.table.ny = 3;
  c.table.values = {1, 2, 3};
  DESPIN_EXPECT_THROW_MSG(validate(c), std::invalid_argument, "table.values");
}

TEST(BeamFrame, RightHandedOrthonormalAroundAim) {
  for (const Vec3& aim : {Vec3(1, 2, 3), Vec3(-1, 0, 0), Vec3(0, 0, 5), Vec3(0, 0, -1)}) {
    const Mat3 m = beam_frame_N(aim);
    EXPECT_LE((m.transpose() * m - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
    EXPECT_LE((m.col(2) - aim.normalized()).norm(), 1e-15);
  }
  // e1 = normalise(aim × ẑ) in the general case.
  const Vec3 aim(-1, 0, 0);
  EXPECT_LE((beam_frame_N(aim).col(0) - aim.cross(Vec3::UnitZ()).normalized()).norm(), 1e-15);
  DESPIN_EXPECT_THROW_MSG(beam_frame_N(Vec3::Zero()), std::invalid_argument, "aim");
}

}  // namespace
}  // namespace despin::physics
