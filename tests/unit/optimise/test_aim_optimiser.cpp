#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "optimise/aim_optimiser.hpp"
#include "optimise_rig.hpp"

namespace despin::optimise {
namespace {

using test::Rig;

const Vec3 kHalf(0.5, 0.7, 0.4);  // test box half-sizes [m]
// A general attitude, so several faces are visible and the box is not symmetric in view.
const Quat kQ(Eigen::AngleAxisd(0.4, Vec3::UnitZ()) * Eigen::AngleAxisd(0.3, Vec3::UnitX()));
const Vec3 kSpin(0.0, 0.0, 0.8267);  // +z spin, 7.6 s period [rad/s]

OptimiserInput input(const Quat& q = kQ) { return {7, q, kSpin, Vec3(-80.0, 0.0, 0.0)}; }

OptimiserConfig config(const char* expr, int n = 64) {
  OptimiserConfig c;
  c.merit_expression = expr;
  c.map_resolution = n;
  return c;
}

double min_valid(const MeritMaps& m, const std::vector<float>& map) {
  double lo = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < map.size(); ++k)
    if (m.valid[k]) lo = std::min(lo, static_cast<double>(map[k]));
  return lo;
}

double distance_to_invalid(const MeritMaps& m, int u, int v) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < m.n * m.n; ++k)
    if (!m.valid[static_cast<size_t>(k)]) best = std::min(best, std::hypot(k % m.n - u, k / m.n - v));
  return best;
}

TEST(AimOptimiser, Fom1DeceleratesTheSpinWithTheMostNegativeLz) {
  Rig rig(test::box(kHalf));
  AimOptimiser opt(*rig.scene, rig.materials, *rig.tracer, config(kFom1));
  const AimDecision d = opt.step(input());
  ASSERT_FALSE(d.hold_fire);
  EXPECT_EQ(d.seq, 7u);
  EXPECT_EQ(d.candidates_evaluated, 8);
  const MeritMaps& m = opt.maps();
  const double lz_min = min_valid(m, m.Lz);
  const double lz_aim = m.Lz[static_cast<size_t>(m.index(d.pixel_u, d.pixel_v))];
  ASSERT_LT(lz_min, 0.0);
  // FOM_1's square terms are ~1e-10 against Lz ~ 1e-6: the aim is the Lz minimum up to the
  // candidates' spread (8 pixels ≥ 2 px apart along the steepest edge) — within 5 %.
  EXPECT_LE(lz_aim, 0.95 * lz_min);
  EXPECT_LT(d.predicted.delta_L_B_kgm2_s.z(), 0.0);
  // On a flat face the lever arm is linear across the spot, so the full beam's ΔL is the
  // one-ray ΔL scaled by its energy-weighted c_m over c_m(Φ_rep) (the Gaussian spreads the
  // fluence over 0..2Φ_rep, where c_m is lower than at its peak).
  const SpotImpulse s = trace_spot(*rig.scene, rig.materials, rig.tracer->bundle().caustic(),
                                   kQ.conjugate() * Vec3(-80.0, 0.0, 0.0),
                                   kQ.conjugate() * d.aim_dir_N, rig.pulse_energy_J());
  ASSERT_GT(s.cm_Ns_J, 0.0);
  EXPECT_LE((d.predicted.delta_L_B_kgm2_s -
             s.delta_L_B_kgm2_s * (d.predicted.mean_cm_Ns_J / s.cm_Ns_J)).norm(),
            1e-4 * s.delta_L_B_kgm2_s.norm());  // measured 7e-8
  EXPECT_LT(d.predicted.mean_cm_Ns_J, s.cm_Ns_J);
  // The aim direction is the chosen pixel's, and its hit point is on the box surface.
  EXPECT_NEAR((d.aim_dir_N - m.direction_N(d.pixel_u, d.pixel_v)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(d.aim_point_B_m.cwiseAbs().cwiseQuotient(kHalf).maxCoeff(), 1.0, 1e-9);
}

TEST(AimOptimiser, Fom2TradesDecelerationForSmallTransverseImpulse) {
  Rig rig(test::box(kHalf));
  AimOptimiser o1(*rig.scene, rig.materials, *rig.tracer, config(kFom1));
  AimOptimiser o2(*rig.scene, rig.materials, *rig.tracer, config(kFom2));
  const AimDecision d1 = o1.step(input()), d2 = o2.step(input());
  ASSERT_FALSE(d1.hold_fire);
  ASSERT_FALSE(d2.hold_fire);
  const Vec3 L1 = d1.predicted.delta_L_B_kgm2_s, L2 = d2.predicted.delta_L_B_kgm2_s;
  const double t1 = std::hypot(L1.x(), L1.y()), t2 = std::hypot(L2.x(), L2.y());
  std::printf("FOM_1: dL_B = (%.3e, %.3e, %.3e)  FOM_2: dL_B = (%.3e, %.3e, %.3e)\n", L1.x(),
              L1.y(), L1.z(), L2.x(), L2.y(), L2.z());
  EXPECT_LT(t2, 0.5 * t1);       // paper §5.2: FOM_2 keeps the transverse impulse small
  EXPECT_LT(L2.z(), 0.0);        // ... and still decelerates
  EXPECT_LT(L1.z(), L2.z());     // ... but less than FOM_1
}

TEST(AimOptimiser, NeverAimsAtARestrictedStrip) {
  // Merit |ΔL|: without restriction the best spot is the plate centre (zero lever arm).
  const double hy = 0.6, hz = 0.4;
  Rig free_rig(test::plate(hy, hz));
  AimOptimiser free_opt(*free_rig.scene, free_rig.materials, *free_rig.tracer, config("L"));
  const AimDecision f = free_opt.step(input(Quat::Identity()));
  ASSERT_FALSE(f.hold_fire);
  EXPECT_LT(std::abs(f.aim_point_B_m.y()), 0.05);

  Rig rig(test::plate(hy, hz, /*restricted_centre_third=*/true));
  AimOptimiser opt(*rig.scene, rig.materials, *rig.tracer, config("L"));
  const AimDecision d = opt.step(input(Quat::Identity()));
  ASSERT_FALSE(d.hold_fire);
  EXPECT_GE(std::abs(d.aim_point_B_m.y()), hy / 3.0);
  const MeritMaps& m = opt.maps();
  for (size_t k = 0; k < m.valid.size(); ++k)
    if (m.valid[k]) {
      EXPECT_GE(std::abs(m.hit_B_m[k].y()), hy / 3.0);
    }
  // Nearest allowed spot: the strip's edge, at the height of the CoM.
  EXPECT_LT(std::abs(d.aim_point_B_m.y()), hy / 3.0 + 0.05);
  EXPECT_LT(std::abs(d.aim_point_B_m.z()), 0.05);
}

TEST(AimOptimiser, RobustModeKeepsTheErosionRadiusFromInvalidPixels) {
  Rig rig(test::box(kHalf));
  AimOptimiser plain(*rig.scene, rig.materials, *rig.tracer, config(kFom1));
  const AimDecision p = plain.step(input());
  ASSERT_FALSE(p.hold_fire);
  // FOM_1 alone aims at an edge pixel.
  EXPECT_LT(distance_to_invalid(plain.maps(), p.pixel_u, p.pixel_v), 5.0);

  OptimiserConfig c = config(kFom1);
  c.robust = true;
  c.jitter_rms_rad = 5.0 * plain.maps().pixel_pitch_rad / c.erosion_jitter_multiple;  // 5 px
  AimOptimiser robust(*rig.scene, rig.materials, *rig.tracer, c);
  const AimDecision r = robust.step(input());
  ASSERT_FALSE(r.hold_fire);
  EXPECT_GE(distance_to_invalid(robust.maps(), r.pixel_u, r.pixel_v), 5.0);
  EXPECT_TRUE(robust.maps().valid_eroded[static_cast<size_t>(robust.maps().index(r.pixel_u, r.pixel_v))]);
  EXPECT_LT(r.predicted.delta_L_B_kgm2_s.z(), 0.0);
}

TEST(AimOptimiser, HoldsFireWithNothingAimableInView) {
  {
    Rig rig(test::plate(0.6, 0.4, false, /*outward_x=*/+1.0));  // we see its back
    AimOptimiser opt(*rig.scene, rig.materials, *rig.tracer, config(kFom2));
    const AimDecision d = opt.step(input(Quat::Identity()));
    EXPECT_TRUE(d.hold_fire);
    EXPECT_EQ(d.candidates_evaluated, 0);
    EXPECT_EQ(d.predicted.energy_fired_J, 0.0);  // nothing was fired
  }
  {
    Rig rig(test::box(kHalf, test::kNoGo));  // all restricted
    AimOptimiser opt(*rig.scene, rig.materials, *rig.tracer, config(kFom2));
    EXPECT_TRUE(opt.step(input()).hold_fire);
    int hits = 0;
    for (const Vec3& h : opt.maps().hit_B_m) hits += std::isfinite(h.x());
    EXPECT_GT(hits, 100);  // the target is in view; it is just not aimable
  }
}

TEST(AimOptimiser, HoldWithoutGainRefusesAPulseThatIsWorseThanIdle) {
  Rig rig(test::box(kHalf));
  // "abs(Lz) + L": idle (no impulse) scores exactly 0 and every pulse that ablates scores
  // more, so with the rule on nothing is worth firing.
  OptimiserConfig strict = config("abs(Lz) + L");
  strict.hold_without_gain = true;
  AimOptimiser held(*rig.scene, rig.materials, *rig.tracer, strict);
  const AimDecision h = held.step(input());
  EXPECT_TRUE(h.hold_fire);
  EXPECT_GT(h.candidates_evaluated, 0);  // it looked, and found nothing better than idle
  EXPECT_GE(h.merit, 0.0);  // the best is at most as good as idle (a non-ablating spot ties)
  // Without the rule the optimiser fires at the least-bad spot, as the paper does.
  AimOptimiser fired(*rig.scene, rig.materials, *rig.tracer, config("abs(Lz) + L"));
  EXPECT_FALSE(fired.step(input()).hold_fire);
  // FOM_1 with the rule: a decelerating pulse (Lz < 0) beats idle and is fired.
  OptimiserConfig fom1 = config(kFom1);
  fom1.hold_without_gain = true;
  AimOptimiser ok(*rig.scene, rig.materials, *rig.tracer, fom1);
  const AimDecision d = ok.step(input());
  ASSERT_FALSE(d.hold_fire);
  EXPECT_LT(d.predicted.delta_L_B_kgm2_s.z(), 0.0);
}

TEST(AimOptimiser, DeterministicAndThreadCountIndependent) {
  Rig rig(test::box(kHalf));
  AimOptimiser a(*rig.scene, rig.materials, *rig.tracer, config(kFom2, 48));
  AimDecision serial;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    serial = a.step(input());
  }
  a.reset();
  EXPECT_EQ(a.maps().n, 0);
  const AimDecision par = a.step(input());
  EXPECT_EQ(serial.pixel_u, par.pixel_u);
  EXPECT_EQ(serial.pixel_v, par.pixel_v);
  EXPECT_EQ(serial.merit, par.merit);
  EXPECT_EQ(serial.predicted.delta_L_B_kgm2_s, par.predicted.delta_L_B_kgm2_s);
}

TEST(AimOptimiser, ConfigIsValidated) {
  Rig rig(test::box(kHalf));
  auto make = [&](OptimiserConfig c) { AimOptimiser o(*rig.scene, rig.materials, *rig.tracer, c); };
  OptimiserConfig c;
  c.map_resolution = 2;
  try {
    make(c);
    ADD_FAILURE() << "map_resolution 2 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("OptimiserConfig.map_resolution"), std::string::npos);
  }
  c = OptimiserConfig{};
  c.jitter_rms_rad = -1e-6;
  EXPECT_THROW(make(c), std::invalid_argument);
  c = OptimiserConfig{};
  c.merit_expression = "Lz +";
  EXPECT_THROW(make(c), std::invalid_argument);
  // The laser inside the target's bounding sphere cannot look at it.
  AimOptimiser o(*rig.scene, rig.materials, *rig.tracer, config(kFom2));
  EXPECT_THROW(o.step({0, Quat::Identity(), kSpin, Vec3(-0.5, 0.0, 0.0)}), std::invalid_argument);
}

}  // namespace
}  // namespace despin::optimise
