// Coupling models (paper Eq. 2) and the material library.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "expect_throw.hpp"
#include "physics/coupling.hpp"
#include "physics/material.hpp"

namespace despin::physics {
namespace {

// Aluminium at 1064 nm, 8 ns (docs/physics.md): Φth 1.54 J/cm², peak at 6.5 J/cm², c = 0.56,
// peak value 23 µN·s/J.
PaperFitParams aluminium(const PulseSpec& pulse) {
  PaperFitParams p;
  p.threshold_J_cm2 = 1.54;
  p.c = 0.56;
  p.atomic_mass_u = 26.9815;
  p.a_J_cm2 = PaperFitCoupling::a_for_peak(6.5, p.threshold_J_cm2, p.c);
  p.b = PaperFitCoupling::b_for_peak_value(p, 6.5, 23e-6, pulse);
  return p;
}

TEST(PaperFitCoupling, APutsPeakWhereDesignSays) {
  // a = c x² / (Φpk − c x), x = 4.96: 0.56·24.6016 / (6.5 − 2.7776) = 3.7011.
  EXPECT_NEAR(PaperFitCoupling::a_for_peak(6.5, 1.54, 0.56), 3.70, 0.01);
  // With Φth = 0 and c = 1 the denominator vanishes: there is no peak.
  DESPIN_EXPECT_THROW_MSG(PaperFitCoupling::a_for_peak(5.0, 0.0, 1.0), std::invalid_argument,
                          "no peak");
  DESPIN_EXPECT_THROW_MSG(PaperFitCoupling::a_for_peak(1.0, 1.54, 0.56), std::invalid_argument,
                          "peak_fluence_J_cm2");
}

TEST(PaperFitCoupling, ZeroAtAndBelowThreshold) {
  const PulseSpec pulse;
  const PaperFitCoupling al(aluminium(pulse));
  EXPECT_EQ(al.threshold_J_cm2(), 1.54);
  EXPECT_EQ(al.cm_Ns_J(1.54, pulse), 0.0);
  EXPECT_EQ(al.cm_Ns_J(1.0, pulse), 0.0);
  EXPECT_EQ(al.cm_Ns_J(0.0, pulse), 0.0);
  EXPECT_EQ(al.cm_Ns_J(-3.0, pulse), 0.0);
  EXPECT_GT(al.cm_Ns_J(1.55, pulse), 0.0);
}

TEST(PaperFitCoupling, AluminiumPeakPositionAndValue) {
  const PulseSpec pulse;  // 1064 nm, 8 ns
  const PaperFitCoupling al(aluminium(pulse));
  EXPECT_NEAR(al.cm_Ns_J(6.5, pulse), 23e-6, 23e-6 * 1e-9);
  double best_phi = 0.0, best = -1.0;
  for (double phi = 1.6; phi <= 30.0; phi += 0.001) {
    const double v = al.cm_Ns_J(phi, pulse);
    if (v > best) { best = v; best_phi = phi; }
  }
  EXPECT_NEAR(best_phi, 6.5, 0.1);
  EXPECT_LE(best, 23e-6 * (1.0 + 1e-9));  // the peak value is the maximum
}

TEST(PaperFitCoupling, ScalesWithWavelengthAndPulseLengthAsEq2) {
  // c_m ∝ (√τ / λ)^c at fixed Φ: doubling λ multiplies c_m by 2^(−c).
  const PulseSpec pulse;
  const PaperFitCoupling al(aluminium(pulse));
  PulseSpec green = pulse;
  green.wavelength_m = 2.0 * pulse.wavelength_m;
  EXPECT_NEAR(al.cm_Ns_J(5.0, green) / al.cm_Ns_J(5.0, pulse), std::pow(2.0, -0.56), 1e-12);
  PulseSpec longer = pulse;
  longer.pulse_length_s = 4.0 * pulse.pulse_length_s;
  EXPECT_NEAR(al.cm_Ns_J(5.0, longer) / al.cm_Ns_J(5.0, pulse), std::pow(2.0, 0.56), 1e-12);
}

TEST(PaperFitCoupling, RejectsBadParametersNamingTheField) {
  PaperFitParams p;
  p.b = 1.0;
  p.a_J_cm2 = std::numeric_limits<double>::quiet_NaN();
  DESPIN_EXPECT_THROW_MSG(PaperFitCoupling{p}, std::invalid_argument, "a_J_cm2");
  p.a_J_cm2 = 3.7;
  p.threshold_J_cm2 = -1.0;
  DESPIN_EXPECT_THROW_MSG(PaperFitCoupling{p}, std::invalid_argument, "threshold_J_cm2");
  p.threshold_J_cm2 = 1.54;
  p.c = 1.5;
  DESPIN_EXPECT_THROW_MSG(PaperFitCoupling{p}, std::invalid_argument, "c = 1.5");
  p.c = 0.56;
  p.atomic_mass_u = 0.0;
  DESPIN_EXPECT_THROW_MSG(PaperFitCoupling{p}, std::invalid_argument, "atomic_mass_u");
  p.atomic_mass_u = 27.0;
  p.b = -2.0;
  DESPIN_EXPECT_THROW_MSG(PaperFitCoupling{p}, std::invalid_argument, "PaperFitParams.b");
}

TEST(TabulatedCoupling, LinearInterpolationAndEnds) {
  const TabulatedCoupling t(1.5, {{2.0, 10e-6}, {4.0, 20e-6}, {8.0, 12e-6}});
  const PulseSpec pulse;
  EXPECT_EQ(t.cm_Ns_J(1.5, pulse), 0.0);
  EXPECT_EQ(t.cm_Ns_J(1.0, pulse), 0.0);
  EXPECT_NEAR(t.cm_Ns_J(1.75, pulse), 5e-6, 1e-18);   // from (Φth, 0) to the first point
  EXPECT_NEAR(t.cm_Ns_J(2.0, pulse), 10e-6, 1e-18);
  EXPECT_NEAR(t.cm_Ns_J(3.0, pulse), 15e-6, 1e-18);   // midpoints are the mean
  EXPECT_NEAR(t.cm_Ns_J(6.0, pulse), 16e-6, 1e-18);
  EXPECT_NEAR(t.cm_Ns_J(8.0, pulse), 12e-6, 1e-18);
  EXPECT_NEAR(t.cm_Ns_J(50.0, pulse), 12e-6, 1e-18);  // last value held
}

TEST(TabulatedCoupling, RefusesBadTablesNamingTheRow) {
  DESPIN_EXPECT_THROW_MSG(TabulatedCoupling(1.5, {{2.0, 1e-5}, {4.0, 2e-5}, {3.0, 1e-5}}),
                          std::invalid_argument, "point 2");
  DESPIN_EXPECT_THROW_MSG(TabulatedCoupling(1.5, {{2.0, 1e-5}, {2.0, 2e-5}}),
                          std::invalid_argument, "strictly increasing");
  DESPIN_EXPECT_THROW_MSG(TabulatedCoupling(1.5, {{2.0, 1e-5}, {4.0, -2e-5}}),
                          std::invalid_argument, "point 1");
  DESPIN_EXPECT_THROW_MSG(TabulatedCoupling(1.5, {{2.0, 1e-5}}), std::invalid_argument,
                          "at least 2");
  DESPIN_EXPECT_THROW_MSG(TabulatedCoupling(1.5, {{1.0, 1e-5}, {4.0, 2e-5}}),
                          std::invalid_argument, "below the threshold");
}

TEST(MaterialLibrary, LookupAndErrors) {
  MaterialLibrary lib;
  auto tab = std::make_shared<TabulatedCoupling>(
      1.0, std::vector<std::pair<double, double>>{{2.0, 1e-5}, {3.0, 2e-5}});
  lib.add({"aluminium", true, tab, "test"});
  lib.add({"solar_cell", false, tab, "test"});
  EXPECT_EQ(lib.size(), 2);
  EXPECT_EQ(lib.index_of("solar_cell"), 1);
  EXPECT_FALSE(lib.at("solar_cell").irradiable);
  EXPECT_TRUE(lib.contains("aluminium"));
  EXPECT_FALSE(lib.contains("mli"));
  EXPECT_EQ(lib.names(), (std::vector<std::string>{"aluminium", "solar_cell"}));
  DESPIN_EXPECT_THROW_MSG(lib.at("mli"), std::out_of_range, "aluminium, solar_cell");
  DESPIN_EXPECT_THROW_MSG(lib.index_of("mli"), std::out_of_range, "'mli'");
  DESPIN_EXPECT_THROW_MSG(lib.add({"aluminium", true, tab, ""}), std::invalid_argument,
                          "duplicate");
  DESPIN_EXPECT_THROW_MSG(lib.add({"kapton", true, nullptr, ""}), std::invalid_argument,
                          "no coupling");
}

}  // namespace
}  // namespace despin::physics
