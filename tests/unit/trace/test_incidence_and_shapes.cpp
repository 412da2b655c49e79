// Oblique incidence (Φ_S = Φ_L cos i per ray), back faces, and the torque-free sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "physics/units.hpp"
#include "trace_rig.hpp"

namespace despin::trace::test {
namespace {

// The plate turned by `angle` about z through the centre of its front face.
geometry::TargetMesh tilted_plate(double angle_rad) {
  geometry::TargetMesh m = make_plate();
  m.rotate(Eigen::AngleAxisd(angle_rad, Vec3::UnitZ()).toRotationMatrix());
  return m;
}

TEST(Incidence, SixtyDegreeTiltUsesCosineReducedSurfaceFluence) {
  const double tilt = units::deg_to_rad(60.0);
  const physics::BeamConfig beam = paper_beam(80.0);
  auto rig = Rig::make(tilted_plate(tilt), beam);
  const PulseOutput out = rig->tracer->fire(PulseInput{});
  expect_energy_conserved(out);
  const Vec3 n = Eigen::AngleAxisd(tilt, Vec3::UnitZ()) * Vec3(-1.0, 0.0, 0.0);
  // Energy per beam cross-section element is unchanged; only c_m sees Φ_L cos i.
  const physics::PulseSpec pulse{beam.wavelength_m, beam.pulse_length_s};
  const auto al = aluminium_coupling();
  const double ref = gaussian_integral(beam.pulse_energy_J, gaussian_radius_m(beam, 80.0),
                                       [&](double phi_L_J_m2) {
                                         return al->cm_Ns_J(
                                             units::J_m2_to_J_cm2(phi_L_J_m2 * 0.5), pulse);
                                       });
  EXPECT_NEAR(-out.delta_p_N_Ns.dot(n), ref, 1e-2 * ref);
  RecordProperty("dp_rel_error_60deg", sci(-out.delta_p_N_Ns.dot(n) / ref - 1.0));
  // Δp is along −n̂ only: no tangential push.
  EXPECT_LT((out.delta_p_N_Ns + out.delta_p_N_Ns.norm() * n).norm(), 1e-12 * ref);
  // The cosine matters: at normal incidence the same pulse couples differently.
  const double normal = gaussian_integral(beam.pulse_energy_J, gaussian_radius_m(beam, 80.0),
                                          [&](double phi_L_J_m2) {
                                            return al->cm_Ns_J(
                                                units::J_m2_to_J_cm2(phi_L_J_m2), pulse);
                                          });
  EXPECT_GT(std::abs(normal - ref), 0.05 * ref);
  const double w = gaussian_radius_m(beam, 80.0);
  const double phi0 = units::J_m2_to_J_cm2(2 * beam.pulse_energy_J / (units::kPi * w * w));
  EXPECT_NEAR(out.peak_fluence_J_cm2, 0.5 * phi0, 1e-3 * phi0);
}

TEST(Incidence, GrazingTiltBelowThresholdGivesExactlyNoImpulse) {
  // Φ_0 cos 86° = 13.07 · 0.0698 = 0.91 J/cm² < Φ_th = 1.54 J/cm².
  const double tilt = units::deg_to_rad(86.0);
  auto rig = Rig::make(tilted_plate(tilt), paper_beam(80.0));
  const PulseOutput out = rig->tracer->fire(PulseInput{});
  expect_energy_conserved(out);
  EXPECT_EQ(out.delta_p_N_Ns, Vec3::Zero());
  EXPECT_EQ(out.delta_L_N_kgm2_s, Vec3::Zero());
  EXPECT_NEAR(out.energy_on_target_J, out.energy_fired_J - out.energy_clipped_J,
              1e-12 * out.energy_fired_J);
  EXPECT_LT(out.peak_fluence_J_cm2, 1.54);
  EXPECT_GT(out.peak_fluence_J_cm2, 0.0);
}

TEST(Incidence, BackFaceTakesEnergyButDoesNotAblate) {
  // A single-sided square at x = 0 whose outward normal is +x: the beam from −x hits its back.
  geometry::TargetMesh m;
  m.source_path = "<test back-facing square>";
  m.material_names = {"aluminium", "restricted"};
  m.vertices_m = {Vec3(0, -0.5, -0.5), Vec3(0, 0.5, -0.5), Vec3(0, 0.5, 0.5), Vec3(0, -0.5, 0.5)};
  add_quad(m, 0, 1, 2, 3, kAluminium);
  ASSERT_GT(m.face_normal(0).x(), 0.99);
  auto rig = Rig::make(std::move(m), paper_beam(80.0));
  const PulseOutput out = rig->tracer->fire(PulseInput{});
  expect_energy_conserved(out);
  EXPECT_EQ(out.hits, static_cast<int>(rig->tracer->bundle().rays().size()));
  EXPECT_NEAR(out.energy_on_target_J, out.energy_fired_J - out.energy_clipped_J,
              1e-12 * out.energy_fired_J);
  EXPECT_EQ(out.delta_p_N_Ns, Vec3::Zero());
  EXPECT_EQ(out.mean_cm_Ns_J, 0.0);
}

TEST(Incidence, OnlyTheFirstSurfaceCounts) {
  // Two plates one behind the other: the rear one (restricted) is shadowed entirely.
  geometry::TargetMesh m = make_plate(kAluminium);
  const geometry::TargetMesh rear = make_box(Vec3(0.5, -0.5, -0.5), Vec3(0.51, 0.5, 0.5), kRestricted);
  const int offset = static_cast<int>(m.vertices_m.size());
  m.vertices_m.insert(m.vertices_m.end(), rear.vertices_m.begin(), rear.vertices_m.end());
  for (const auto& t : rear.triangles) m.triangles.emplace_back((t.array() + offset).matrix());
  m.face_material.insert(m.face_material.end(), rear.face_material.begin(),
                         rear.face_material.end());
  auto rig = Rig::make(std::move(m), paper_beam(80.0));
  const PulseOutput out = rig->tracer->fire(PulseInput{});
  expect_energy_conserved(out);
  EXPECT_EQ(out.energy_restricted_J, 0.0);
  EXPECT_NEAR(out.energy_on_target_J, out.energy_fired_J - out.energy_clipped_J,
              1e-12 * out.energy_fired_J);
}

// Icosphere turned so that face `f0` has its circumcentre on −x (facing the laser).
geometry::TargetMesh facing_icosphere(int f0) {
  geometry::TargetMesh m = make_icosphere(1.0, 3, kAluminium);
  const Quat q = Quat::FromTwoVectors(m.face_normal(f0), -Vec3::UnitX());
  m.rotate(q.toRotationMatrix());
  return m;
}

// For a triangle with its vertices on a sphere, the foot of the perpendicular from the
// centre is the circumcentre, so a beam centred there pushes along a line through the
// centre: no torque, whatever the incidence.
TEST(Sphere, CentredAimGivesNoTorque) {
  auto rig = Rig::make(facing_icosphere(0), paper_beam(79.0));
  const PulseOutput out = rig->tracer->fire(PulseInput{});
  expect_energy_conserved(out);
  ASSERT_GT(out.delta_p_N_Ns.norm(), 0.0);
  const double r = 1.0;
  EXPECT_LT(out.delta_L_N_kgm2_s.norm(), 1e-3 * r * out.delta_p_N_Ns.norm());
  RecordProperty("dL_over_r_dp",
                 sci(out.delta_L_N_kgm2_s.norm() / (r * out.delta_p_N_Ns.norm())));
  EXPECT_GT(out.delta_p_N_Ns.x(), 0.0);
}

TEST(Sphere, AimAtAnyFacetCircumcentreGivesNoTorque) {
  const geometry::TargetMesh sphere = facing_icosphere(0);
  auto rig = Rig::make(sphere, paper_beam(79.0));
  int tested = 0;
  for (int f = 0; f < static_cast<int>(sphere.triangles.size()); f += 7) {
    const Vec3 n = sphere.face_normal(f);
    if (n.x() > -0.6) continue;  // keep to facets seen within ~53° of normal incidence
    const Vec3 c = n * n.dot(sphere.vertices_m[static_cast<size_t>(sphere.triangles[f][0])]);
    PulseInput in;
    in.aim_dir_N = aim_at(in.laser_position_N_m, c);
    const PulseOutput out = rig->tracer->fire(in);
    expect_energy_conserved(out);
    ASSERT_GT(out.delta_p_N_Ns.norm(), 0.0) << "facet " << f;
    EXPECT_LT(out.delta_L_N_kgm2_s.norm(), 1e-3 * c.norm() * out.delta_p_N_Ns.norm())
        << "facet " << f;
    // The push is along the facet normal (all rays land on the facet).
    EXPECT_LT((out.delta_p_N_Ns.normalized() + n).norm(), 1e-9) << "facet " << f;
    ++tested;
  }
  EXPECT_GE(tested, 5);
}

}  // namespace
}  // namespace despin::trace::test
