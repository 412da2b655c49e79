// Normal incidence on a large flat aluminium plate: the tracer's impulse must equal the
// closed-form fluence integral −n̂ ∫ c_m(Φ(r)) Φ(r) 2πr dr of the Gaussian profile.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "physics/units.hpp"
#include "trace_rig.hpp"

namespace despin::trace::test {
namespace {

// |Δp| of a Gaussian pulse on an infinite plate at incidence cos i, by quadrature.
double reference_impulse_Ns(const physics::BeamConfig& beam, const physics::CouplingModel& cm,
                            double depth_m, double cos_i) {
  const double w = gaussian_radius_m(beam, depth_m);
  const physics::PulseSpec pulse{beam.wavelength_m, beam.pulse_length_s};
  return gaussian_integral(beam.pulse_energy_J, w, [&](double phi_L_J_m2) {
    return cm.cm_Ns_J(units::J_m2_to_J_cm2(phi_L_J_m2 * cos_i), pulse);
  });
}

void check_normal_incidence(double focus_m) {
  const physics::BeamConfig beam = paper_beam(focus_m);
  auto rig = Rig::make(make_plate(), beam);
  PulseInput in;  // laser at (−80, 0, 0), aim +x
  const PulseOutput out = rig->tracer->fire(in);
  expect_energy_conserved(out);

  const double ref = reference_impulse_Ns(beam, *aluminium_coupling(), 80.0, 1.0);
  ASSERT_GT(ref, 0.0);
  // Δp = −n̂ |Δp| with n̂ = −x: all along +x.
  EXPECT_NEAR(out.delta_p_N_Ns.x(), ref, 5e-3 * ref) << "focus " << focus_m;
  ::testing::Test::RecordProperty("dp_rel_error_focus_" + std::to_string(static_cast<int>(focus_m)),
                                  sci(out.delta_p_N_Ns.x() / ref - 1.0));
  EXPECT_NEAR(out.delta_p_N_Ns.y(), 0.0, 1e-12 * ref);
  EXPECT_NEAR(out.delta_p_N_Ns.z(), 0.0, 1e-12 * ref);
  // Everything passes the aperture lands on the plate.
  EXPECT_NEAR(out.energy_on_target_J, out.energy_fired_J - out.energy_clipped_J,
              1e-12 * out.energy_fired_J);
  EXPECT_EQ(out.energy_missed_J, 0.0);
  EXPECT_EQ(out.energy_restricted_J, 0.0);
  EXPECT_EQ(out.hits, static_cast<int>(rig->tracer->bundle().rays().size()));
  // Peak fluence: Φ_0 = 2E/(πw²) at the beam centre (innermost ray at ρ = 0.0125 w).
  const double w = gaussian_radius_m(beam, 80.0);
  const double phi0_J_cm2 = units::J_m2_to_J_cm2(2.0 * beam.pulse_energy_J / (units::kPi * w * w));
  EXPECT_NEAR(out.peak_fluence_J_cm2, phi0_J_cm2, 1e-3 * phi0_J_cm2);
  // Energy-weighted mean c_m: Σ c_m E = |Δp| at normal incidence.
  EXPECT_NEAR(out.mean_cm_Ns_J * out.energy_on_target_J, out.delta_p_N_Ns.norm(),
              1e-12 * out.delta_p_N_Ns.norm());
  // The footprint is centred on the axis through the centre of mass, so ΔL = Σ r × Δp
  // vanishes up to the bundle's energy centroid offset (far below a micrometre).
  EXPECT_LT(out.delta_L_N_kgm2_s.norm(), 1e-3 * w * out.delta_p_N_Ns.norm());
}

TEST(FlatPlate, NormalIncidenceAtFocusMatchesQuadrature) {
  // Φ_0 = 13.07 J/cm²: the centre is above the 6.5 J/cm² optimum, the wings below threshold.
  check_normal_incidence(80.0);
}

TEST(FlatPlate, NormalIncidenceDefocusedMatchesQuadrature) {
  check_normal_incidence(78.0);  // Φ_0 = 11.9 J/cm²
  check_normal_incidence(70.0);  // Φ_0 = 3.5 J/cm²: rising branch, threshold at r = 0.57 w
}

TEST(FlatPlate, BelowThresholdEverywhereGivesNoImpulse) {
  // Focus 40 m before the plate: w(80) = 9.5 mm, Φ_0 = 0.30 J/cm² < 1.54 J/cm².
  const physics::BeamConfig beam = paper_beam(40.0);
  ASSERT_LT(units::J_m2_to_J_cm2(2 * beam.pulse_energy_J /
                                 (units::kPi * std::pow(gaussian_radius_m(beam, 80.0), 2))),
            1.54);
  auto rig = Rig::make(make_plate(), beam);
  const PulseOutput out = rig->tracer->fire(PulseInput{});
  expect_energy_conserved(out);
  EXPECT_EQ(out.delta_p_N_Ns, Vec3::Zero());
  EXPECT_EQ(out.delta_L_N_kgm2_s, Vec3::Zero());
  EXPECT_EQ(out.mean_cm_Ns_J, 0.0);
  EXPECT_NEAR(out.energy_on_target_J, out.energy_fired_J - out.energy_clipped_J,
              1e-12 * out.energy_fired_J);
}

TEST(FlatPlate, OffCentreAimGivesTorqueAboutTheAimPoint) {
  const physics::BeamConfig beam = paper_beam(80.0);
  auto rig = Rig::make(make_plate(), beam);
  PulseInput in;
  const Vec3 r_aim(0.0, 0.2, 0.1);
  in.aim_dir_N = aim_at(in.laser_position_N_m, r_aim);
  const PulseOutput out = rig->tracer->fire(in);
  expect_energy_conserved(out);
  // Incidence 0.16° off normal: |Δp| stays the normal-incidence integral.
  const double ref = reference_impulse_Ns(beam, *aluminium_coupling(), 80.0, 1.0);
  EXPECT_NEAR(out.delta_p_N_Ns.x(), ref, 5e-3 * ref);
  const Vec3 expected = r_aim.cross(out.delta_p_N_Ns);
  ::testing::Test::RecordProperty(
      "dL_rel_error", sci((out.delta_L_N_kgm2_s - expected).norm() / expected.norm()));
  EXPECT_LT((out.delta_L_N_kgm2_s - expected).norm(), 1e-3 * expected.norm())
      << "ΔL " << out.delta_L_N_kgm2_s.transpose() << " expected " << expected.transpose();
}

TEST(FlatPlate, RestrictedMaterialCountsEnergyAndStillPushes) {
  const physics::BeamConfig beam = paper_beam(80.0);
  auto rig = Rig::make(make_plate(kRestricted), beam);
  const PulseOutput out = rig->tracer->fire(PulseInput{});
  expect_energy_conserved(out);
  EXPECT_EQ(out.energy_on_target_J, 0.0);
  EXPECT_NEAR(out.energy_restricted_J, out.energy_fired_J - out.energy_clipped_J,
              1e-12 * out.energy_fired_J);
  // Its own coupling (threshold 0.8 J/cm², peak 40 µN·s/J at 3 J/cm²) sets the impulse.
  const double ref = reference_impulse_Ns(beam, *restricted_coupling(), 80.0, 1.0);
  EXPECT_NEAR(out.delta_p_N_Ns.x(), ref, 5e-3 * ref);
}

TEST(FlatPlate, BeamThatMissesGivesNothing) {
  auto rig = Rig::make(make_plate(), paper_beam(80.0));
  PulseInput in;
  in.aim_dir_N = aim_at(in.laser_position_N_m, Vec3(0.0, 2.0, 0.0));  // 1.5 m past the edge
  in.record_hits = true;
  const PulseOutput out = rig->tracer->fire(in);
  expect_energy_conserved(out);
  EXPECT_EQ(out.hits, 0);
  EXPECT_TRUE(out.hit_points.empty());
  EXPECT_EQ(out.delta_p_N_Ns, Vec3::Zero());
  EXPECT_EQ(out.delta_L_N_kgm2_s, Vec3::Zero());
  EXPECT_EQ(out.energy_on_target_J + out.energy_restricted_J, 0.0);
  EXPECT_NEAR(out.energy_missed_J, out.energy_fired_J - out.energy_clipped_J,
              1e-12 * out.energy_fired_J);
}

TEST(FlatPlate, ApertureClippingIsReportedNotTraced) {
  // R_ap = w(0) = 19 mm clips exp(−2) = 13.5 % of the Gaussian (minus the bundle's 2.5 w cut).
  physics::BeamConfig beam = paper_beam(80.0);
  beam.aperture_radius_m = gaussian_radius_m(beam, 0.0);
  auto rig = Rig::make(make_plate(), beam);
  const PulseOutput out = rig->tracer->fire(PulseInput{});
  expect_energy_conserved(out);
  EXPECT_NEAR(out.energy_clipped_J / out.energy_fired_J, std::exp(-2.0), 2e-3);
  EXPECT_NEAR(out.energy_on_target_J, out.energy_fired_J - out.energy_clipped_J,
              1e-12 * out.energy_fired_J);
}

TEST(FlatPlate, HitRecordsAddUpToTheTotals) {
  auto rig = Rig::make(make_plate(), paper_beam(80.0));
  PulseInput in;
  in.record_hits = true;
  const PulseOutput out = rig->tracer->fire(in);
  ASSERT_EQ(static_cast<int>(out.hit_points.size()), out.hits);
  double energy = 0.0, peak = 0.0;
  for (const HitRecord& h : out.hit_points) {
    energy += h.energy_J;
    peak = std::max(peak, h.phi_S_J_cm2);
    EXPECT_EQ(h.material, kAluminium);
    EXPECT_NEAR(h.r_B_m.x(), 0.0, 1e-12);  // on the front face, refined in double
  }
  EXPECT_NEAR(energy, out.energy_on_target_J, 1e-12 * energy);
  EXPECT_EQ(peak, out.peak_fluence_J_cm2);
}

TEST(FlatPlate, MeanFluenceIsHalfThePeakForAGaussianAtNormalIncidence) {
  // Energy-weighted mean of a Gaussian: ∫Φ² dA / ∫Φ dA = Φ_peak / 2 = E / (π w0²) at focus.
  const physics::BeamConfig beam = paper_beam(80.0);
  auto rig = Rig::make(make_plate(), beam);
  const PulseOutput out = rig->tracer->fire(PulseInput{});
  const double expected_J_cm2 =
      beam.pulse_energy_J / (M_PI * beam.waist_radius_m * beam.waist_radius_m) * 1e-4;
  EXPECT_NEAR(out.mean_fluence_J_cm2, expected_J_cm2, 0.01 * expected_J_cm2);
  EXPECT_NEAR(out.peak_fluence_J_cm2, 2.0 * expected_J_cm2, 0.01 * 2.0 * expected_J_cm2);
}

}  // namespace
}  // namespace despin::trace::test
