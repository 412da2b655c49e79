// Ray sampling of the beam's cross-section: equal-area (the reference) and equal-energy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "physics/beam.hpp"
#include "physics/beam_sampling.hpp"

namespace despin::physics {
namespace {

constexpr double kPi = 3.14159265358979323846;

BeamConfig beam(ProfileKind kind, RaySampling s, int rays = 6000) {
  BeamConfig c;
  c.aperture_radius_m = 50.0;  // nothing clipped
  c.profile = kind;
  c.super_gaussian_order = 6.0;
  c.rays_per_pulse = rays;
  c.sampling = s;
  return c;
}

double fraction_within(const RayBundle& b, double rho) {
  const auto n = std::count_if(b.rays().begin(), b.rays().end(), [&](const BeamRay& r) {
    return std::hypot(r.xi0, r.eta0) <= rho;
  });
  return static_cast<double>(n) / static_cast<double>(b.rays().size());
}

TEST(RaySampling, EqualAreaIsTheReferenceLatticeBitForBit) {
  const RayBundle b(beam(ProfileKind::kGaussian, RaySampling::kEqualArea, 20000));
  const double ga = kPi * (3.0 - std::sqrt(5.0));
  for (int i : {0, 1, 4321, 19999}) {
    const double rho = 2.5 * std::sqrt((i + 0.5) / 20000);
    EXPECT_EQ(b.rays()[static_cast<size_t>(i)].xi0, rho * std::cos(i * ga));
    EXPECT_EQ(b.rays()[static_cast<size_t>(i)].eta0, rho * std::sin(i * ga));
    EXPECT_EQ(b.rays()[static_cast<size_t>(i)].area_norm, kPi * 2.5 * 2.5 / 20000);
  }
}

TEST(RaySampling, EqualEnergyGaussianRaysCarryEqualEnergyAtTheProfileFluence) {
  const RayBundle b(beam(ProfileKind::kGaussian, RaySampling::kEqualEnergy));
  const double e = 0.42 / 6000;
  for (const BeamRay& r : b.rays()) ASSERT_NEAR(r.energy_J, e, 1e-12 * e);
  // Rays within ρ are the energy fraction within ρ (1 − e^{−2ρ²}), to one ray.
  for (double rho : {0.5, 1.03, 1.5}) {
    EXPECT_NEAR(fraction_within(b, rho), -std::expm1(-2 * rho * rho), 1.0 / 6000) << rho;
  }
  // Each ray reports the Gaussian's own fluence 2E/(πw²)·e^{−2ρ²} at its position, scaled
  // like every bundle so the rays on ρ ≤ 2.5 carry the whole pulse (1 / (1 − e^{−12.5})).
  const double w = b.caustic().radius_at_m(83.0);
  for (size_t i : {size_t{0}, size_t{3000}, size_t{5999}}) {
    const BeamRay& r = b.rays()[i];
    const double expect = 2 * 0.42 / (kPi * w * w) *
                          std::exp(-2 * (r.xi0 * r.xi0 + r.eta0 * r.eta0)) / -std::expm1(-12.5);
    EXPECT_NEAR(b.fluence_at_J_m2(r, 83.0) / expect, 1.0, 1e-9);
  }
}

TEST(RaySampling, EqualEnergyRmsRadiusAndClippingFollowTheCaustic) {
  BeamConfig cfg = beam(ProfileKind::kGaussian, RaySampling::kEqualEnergy);
  const RayBundle b(cfg);
  for (double z : {0.0, 80.0, 95.0}) {
    double er2 = 0, e = 0;
    for (const BeamRay& r : b.rays()) {
      e += r.energy_J;
      er2 += r.energy_J * b.position_at_m(r, z).squaredNorm();
    }
    EXPECT_NEAR(std::sqrt(2 * er2 / e) / b.caustic().radius_at_m(z), 1.0, 2e-3) << z;
  }
  cfg.aperture_radius_m = 0.8 * b.caustic().radius_at_m(0.0);
  const RayBundle clipped(cfg);
  EXPECT_NEAR(clipped.energy_clipped_J() / 0.42 / std::exp(-2 * 0.64), 1.0, 2e-3);
}

TEST(RaySampling, EqualEnergyNumericProfilesCarryThePulseEvenly) {
  for (ProfileKind kind : {ProfileKind::kTopHat, ProfileKind::kSuperGaussian}) {
    const RayBundle b(beam(kind, RaySampling::kEqualEnergy));
    double sum = 0, lo = 1e9, hi = 0;
    for (const BeamRay& r : b.rays()) {
      sum += r.energy_J;
      lo = std::min(lo, r.energy_J);
      hi = std::max(hi, r.energy_J);
    }
    EXPECT_NEAR(sum, 0.42, 1e-9 * 0.42);
    EXPECT_LT(hi / lo - 1.0, 1e-3) << static_cast<int>(kind);  // axisymmetric: equal energies
  }
  // The top-hat's energy is uniform over the unit disc: a quarter of the rays inside ρ = 1/2.
  const RayBundle th(beam(ProfileKind::kTopHat, RaySampling::kEqualEnergy));
  EXPECT_NEAR(fraction_within(th, 0.5), 0.25, 2.0 / 6000);
}

TEST(RaySampling, RefusesAnEmptyDisc) {
  const BeamCaustic c(beam(ProfileKind::kGaussian, RaySampling::kEqualEnergy));
  EXPECT_THROW(disc_samples(c, 0.0, 100, RaySampling::kEqualEnergy), std::invalid_argument);
  EXPECT_THROW(disc_samples(c, 2.5, 0, RaySampling::kEqualArea), std::invalid_argument);
}

}  // namespace
}  // namespace despin::physics
