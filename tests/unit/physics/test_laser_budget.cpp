// The paper's §3 laser budget (Eqs. 3, 4): 2.95 mm, 2.08 mm, 1.43 mm, 0.237 mrad, ≈ 40 mm.
#include <gtest/gtest.h>

#include <cmath>

#include "expect_throw.hpp"
#include "physics/laser_budget.hpp"

namespace despin::physics {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(LaserBudget, ReproducesPaperFigures) {
  const LaserBudget b = compute_laser_budget(LaserBudgetInput{});
  EXPECT_NEAR(b.spot_radius_threshold_normal_mm, 2.95, 0.02 * 2.95);
  EXPECT_NEAR(b.spot_radius_threshold_incidence_mm, 2.08, 0.02 * 2.08);
  EXPECT_NEAR(b.waist_for_fluence_mm, 1.43, 0.02 * 1.43);
  EXPECT_NEAR(b.divergence_mrad, 0.237, 0.02 * 0.237);
  // Paper: ≈ 40 mm at 80 m with M² = 2; the exact Gaussian formula gives 37.8 mm.
  EXPECT_GE(b.aperture_beam_radius_mm, 37.2);
  EXPECT_LE(b.aperture_beam_radius_mm, 40.8);
}

TEST(LaserBudget, MatchesClosedForms) {
  const LaserBudgetInput in;
  const LaserBudget b = compute_laser_budget(in);
  // w0 = √(E / (π Φ)) with Φ = 6.5e4 J/m².
  const double w0 = std::sqrt(0.42 / (kPi * 6.5e4));
  EXPECT_NEAR(b.waist_for_fluence_mm, 1e3 * w0, 1e-12);
  // 60° incidence halves the area: radius scales with √cos 60° = √0.5.
  EXPECT_NEAR(b.spot_radius_threshold_incidence_mm / b.spot_radius_threshold_normal_mm,
              std::sqrt(0.5), 1e-12);
  // Average fluence over π w0² is Φ, so the Gaussian peak is 2Φ = 13 J/cm².
  EXPECT_NEAR(b.peak_fluence_J_cm2, 13.0, 1e-9);
  const double zr1 = kPi * w0 * w0 / 1064e-9;
  EXPECT_NEAR(b.rayleigh_range_m, zr1, 1e-9 * zr1);
  const double zr2 = zr1 / 2.0;
  const double r_ap = w0 * std::sqrt(1.0 + (80.0 / zr2) * (80.0 / zr2));
  EXPECT_NEAR(b.aperture_beam_radius_mm, 1e3 * r_ap, 1e-9);
}

TEST(LaserBudget, RejectsBadInput) {
  LaserBudgetInput in;
  in.incidence_deg = 90.0;
  DESPIN_EXPECT_THROW_MSG(compute_laser_budget(in), std::invalid_argument, "incidence_deg");
  in = LaserBudgetInput{};
  in.m2 = 0.9;
  DESPIN_EXPECT_THROW_MSG(compute_laser_budget(in), std::invalid_argument, "m2");
  in = LaserBudgetInput{};
  in.pulse_energy_J = 0.0;
  DESPIN_EXPECT_THROW_MSG(compute_laser_budget(in), std::invalid_argument, "pulse_energy_J");
}

}  // namespace
}  // namespace despin::physics
