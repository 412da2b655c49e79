// Frames (attitude, jitter, position offsets) and bit-identical results for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "physics/units.hpp"
#include "trace_rig.hpp"

namespace despin::trace::test {
namespace {

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

void expect_bit_identical(const PulseOutput& a, const PulseOutput& b) {
  EXPECT_TRUE(same_bits(a.delta_p_N_Ns, b.delta_p_N_Ns));
  EXPECT_TRUE(same_bits(a.delta_p_B_Ns, b.delta_p_B_Ns));
  EXPECT_TRUE(same_bits(a.delta_L_N_kgm2_s, b.delta_L_N_kgm2_s));
  EXPECT_TRUE(same_bits(a.delta_L_B_kgm2_s, b.delta_L_B_kgm2_s));
  EXPECT_EQ(a.energy_fired_J, b.energy_fired_J);
  EXPECT_EQ(a.energy_clipped_J, b.energy_clipped_J);
  EXPECT_EQ(a.energy_on_target_J, b.energy_on_target_J);
  EXPECT_EQ(a.energy_restricted_J, b.energy_restricted_J);
  EXPECT_EQ(a.energy_missed_J, b.energy_missed_J);
  EXPECT_EQ(a.hits, b.hits);
  EXPECT_EQ(a.peak_fluence_J_cm2, b.peak_fluence_J_cm2);
  EXPECT_EQ(a.mean_cm_Ns_J, b.mean_cm_Ns_J);
  ASSERT_EQ(a.hit_points.size(), b.hit_points.size());
  for (size_t i = 0; i < a.hit_points.size(); ++i) {
    EXPECT_TRUE(same_bits(a.hit_points[i].r_B_m, b.hit_points[i].r_B_m)) << i;
    EXPECT_EQ(a.hit_points[i].phi_S_J_cm2, b.hit_points[i].phi_S_J_cm2) << i;
    EXPECT_EQ(a.hit_points[i].energy_J, b.hit_points[i].energy_J) << i;
  }
}

// A box of two materials at a general attitude, hit off-centre across an edge.
geometry::TargetMesh two_material_box() {
  geometry::TargetMesh m = make_box(Vec3(-0.6, -0.4, -0.9), Vec3(0.6, 0.4, 0.9), kAluminium);
  m.face_material[2] = m.face_material[3] = kRestricted;  // +x face
  m.face_material[6] = m.face_material[7] = kRestricted;  // +y face
  return m;
}

PulseInput general_pulse() {
  PulseInput in;
  in.q_BN = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  in.aim_dir_N = aim_at(in.laser_position_N_m, Vec3(0.0, 0.15, -0.1));
  in.disturbance.jitter_angle_1_rad = 2e-5;
  in.disturbance.jitter_angle_2_rad = -3e-5;
  in.record_hits = true;
  return in;
}

TEST(Determinism, BitIdenticalForOneAndTwoThreads) {
  physics::BeamConfig beam = paper_beam(70.0, 20000);  // w(80) ≈ 2.8 mm: spans several faces
  TracerConfig one{.block_size = 256, .max_threads = 1};
  TracerConfig two{.block_size = 256, .max_threads = 2};
  TracerConfig all{.block_size = 256, .max_threads = 0};
  auto r1 = Rig::make(two_material_box(), beam, one);
  auto r2 = Rig::make(two_material_box(), beam, two);
  auto r0 = Rig::make(two_material_box(), beam, all);
  const PulseInput in = general_pulse();
  const PulseOutput a = r1->tracer->fire(in);
  const PulseOutput b = r2->tracer->fire(in);
  const PulseOutput c = r0->tracer->fire(in);
  expect_energy_conserved(a);
  ASSERT_GT(a.hits, 0);
  ASSERT_GT(a.delta_L_N_kgm2_s.norm(), 0.0);
  expect_bit_identical(a, b);
  expect_bit_identical(a, c);
  expect_bit_identical(a, r2->tracer->fire(in));  // and from call to call
}

TEST(Determinism, EveryQueryStyleAgreesWithSingleRays) {
  // Packets and streams return the same first hits; outputs agree to rounding.
  const physics::BeamConfig beam = paper_beam(70.0, 5000);
  const PulseInput in = general_pulse();
  PulseOutput ref;
  for (RayQuery q : {RayQuery::kSingle, RayQuery::kPacket4, RayQuery::kPacket8,
                     RayQuery::kPacket16, RayQuery::kStream}) {
    TracerConfig cfg;
    cfg.query = q;
    auto rig = Rig::make(two_material_box(), beam, cfg);
    const PulseOutput out = rig->tracer->fire(in);
    expect_energy_conserved(out);
    if (q == RayQuery::kSingle) {
      ref = out;
      continue;
    }
    EXPECT_EQ(out.hits, ref.hits) << to_string(q);
    EXPECT_NEAR((out.delta_p_N_Ns - ref.delta_p_N_Ns).norm(), 0.0, 1e-9 * ref.delta_p_N_Ns.norm())
        << to_string(q);
    EXPECT_NEAR((out.delta_L_N_kgm2_s - ref.delta_L_N_kgm2_s).norm(), 0.0,
                1e-9 * ref.delta_L_N_kgm2_s.norm())
        << to_string(q);
  }
}

TEST(Frames, AttitudeEqualsRotatingTheMesh) {
  // Tracing mesh B at attitude q_BN equals tracing the mesh rotated into N at identity.
  const physics::BeamConfig beam = paper_beam(80.0, 5000);
  const Quat q(Eigen::AngleAxisd(0.4, Vec3(0.3, -1.0, 0.5).normalized()));
  auto body = Rig::make(make_plate(), beam);
  geometry::TargetMesh turned = make_plate();
  turned.rotate(q.toRotationMatrix());
  auto inertial = Rig::make(std::move(turned), beam);
  PulseInput in;
  in.aim_dir_N = aim_at(in.laser_position_N_m, Vec3(0.0, 0.1, 0.05));
  const PulseOutput ref = inertial->tracer->fire(in);
  in.q_BN = q;
  const PulseOutput out = body->tracer->fire(in);
  const double p = ref.delta_p_N_Ns.norm(), L = ref.delta_L_N_kgm2_s.norm();
  ASSERT_GT(p, 0.0);
  EXPECT_LT((out.delta_p_N_Ns - ref.delta_p_N_Ns).norm(), 1e-9 * p);
  EXPECT_LT((out.delta_L_N_kgm2_s - ref.delta_L_N_kgm2_s).norm(), 1e-9 * L);
  // Body-frame outputs are the N ones rotated back: v_B = q_BN⁻¹ v_N.
  EXPECT_LT((q.conjugate() * out.delta_p_N_Ns - out.delta_p_B_Ns).norm(), 1e-12 * p);
  EXPECT_LT((q.conjugate() * out.delta_L_N_kgm2_s - out.delta_L_B_kgm2_s).norm(), 1e-12 * L);
  EXPECT_EQ(out.hits, ref.hits);
}

TEST(Frames, JitterMovesTheBeamCentreBy80mTimesTheAngle) {
  const physics::BeamConfig beam = paper_beam(80.0, 10000);
  auto rig = Rig::make(make_plate(), beam);
  PulseInput in;
  in.record_hits = true;
  in.disturbance.jitter_angle_1_rad = 1.0e-3;
  in.disturbance.jitter_angle_2_rad = -0.5e-3;
  const PulseOutput out = rig->tracer->fire(in);
  expect_energy_conserved(out);
  // Nominal beam frame for aim +x: e1 = x̂ × ẑ = −ŷ, e2 = x̂ × e1 = −ẑ. A rotation θ1 about e1
  // tilts the axis towards −e2, θ2 about e2 towards +e1: centre ≈ 80 m (θ2 e1 − θ1 e2).
  const Vec3 e1(0, -1, 0), e2(0, 0, -1);
  const Vec3 centre = 80.0 * (in.disturbance.jitter_angle_2_rad * e1 -
                              in.disturbance.jitter_angle_1_rad * e2);  // (0, 0.04, 0.08)
  Vec3 weighted = Vec3::Zero();
  double energy = 0.0;
  for (const HitRecord& h : out.hit_points) {
    weighted += h.energy_J * h.r_B_m;
    energy += h.energy_J;
  }
  // Small-angle error 80 m · θ²/2 ≈ 4e-5 m.
  EXPECT_LT((weighted / energy - centre).norm(), 1e-4);
  const Vec3 expected = centre.cross(out.delta_p_N_Ns);
  EXPECT_LT((out.delta_L_N_kgm2_s - expected).norm(), 1e-3 * expected.norm());
}

TEST(Frames, TargetOffsetEqualsOppositeServicerOffset) {
  auto rig = Rig::make(make_plate(), paper_beam(80.0, 5000));
  PulseInput target_moved;
  target_moved.disturbance.target_offset_N_m = Vec3(0.0, 0.1, 0.0);
  PulseInput laser_moved;
  laser_moved.disturbance.servicer_offset_N_m = Vec3(0.0, -0.1, 0.0);
  const PulseOutput a = rig->tracer->fire(target_moved);
  const PulseOutput b = rig->tracer->fire(laser_moved);
  expect_bit_identical(a, b);
  // The beam lands 0.1 m to −y of the centre of mass.
  const Vec3 expected = Vec3(0.0, -0.1, 0.0).cross(a.delta_p_N_Ns);
  EXPECT_LT((a.delta_L_N_kgm2_s - expected).norm(), 1e-3 * expected.norm());
}

TEST(Validation, RefusesBadConfigAndInputs) {
  auto rig = Rig::make(make_plate(), paper_beam(80.0, 1000));
  TracerConfig bad;
  bad.block_size = 0;
  EXPECT_THROW(AblationTracer(*rig->scene, rig->library, paper_beam(80.0, 1000), bad),
               std::invalid_argument);
  bad = {};
  bad.max_threads = -1;
  EXPECT_THROW(AblationTracer(*rig->scene, rig->library, paper_beam(80.0, 1000), bad),
               std::invalid_argument);
  PulseInput in;
  in.aim_dir_N = Vec3(2.0, 0.0, 0.0);
  EXPECT_THROW(rig->tracer->fire(in), std::invalid_argument);
  in = {};
  in.q_BN = Quat(2.0, 0.0, 0.0, 0.0);
  EXPECT_THROW(rig->tracer->fire(in), std::invalid_argument);
  in = {};
  in.laser_position_N_m.x() = std::nan("");
  EXPECT_THROW(rig->tracer->fire(in), std::invalid_argument);
  // A face material outside the library.
  geometry::TargetMesh m = make_plate();
  m.face_material[0] = 5;
  geometry::EmbreeScene scene(m);
  EXPECT_THROW(AblationTracer(scene, rig->library, paper_beam(80.0, 1000)), std::invalid_argument);
}

}  // namespace
}  // namespace despin::trace::test
