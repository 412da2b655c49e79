#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>

#include "optimise/merit_maps.hpp"
#include "optimise_rig.hpp"

namespace despin::optimise {
namespace {

using test::Rig;

constexpr double kHy = 0.6, kHz = 0.4;  // plate half-sizes [m]
const Vec3 kLaser(-80.0, 0.0, 0.0);

MeritMaps render(const Rig& rig, int n, const char* expr = kFom2, Quat q = Quat::Identity()) {
  MeritExpression merit(expr);
  MapRenderInput in;
  in.q_BN = q;
  in.laser_position_N_m = kLaser;
  in.energy_J = rig.pulse_energy_J();
  in.n = n;
  MeritMaps maps;
  render_merit_maps(*rig.scene, rig.materials, rig.tracer->bundle().caustic(), merit, in, maps);
  return maps;
}

// w(z) = w0 √(1 + ((z − z_f)/z_R)²), z_R = π w0²/(M² λ), written out here on purpose.
double radius_m(const physics::BeamConfig& b, double z) {
  const double zr = units::kPi * b.waist_radius_m * b.waist_radius_m / (b.m2 * b.wavelength_m);
  const double x = (z - b.focus_distance_m) / zr;
  return b.waist_radius_m * std::sqrt(1.0 + x * x);
}

TEST(MeritMaps, PlateFacingTheLaserMatchesRCrossDeltaPExactly) {
  Rig rig(test::plate(kHy, kHz));
  const MeritMaps maps = render(rig, 64);
  const physics::BeamConfig b = test::beam();
  const double E = rig.pulse_energy_J();
  const physics::PulseSpec pulse{b.wavelength_m, b.pulse_length_s};
  int checked = 0;
  for (int k = 0; k < maps.n * maps.n; k += 37) {
    if (!maps.valid[static_cast<size_t>(k)]) continue;
    const int u = k % maps.n, v = k / maps.n;
    const Vec3 d = maps.direction_N(u, v);
    // Independent: the ray meets x = 0 at t = 80/d_x; Δp = +x̂ c_m E (normal −x̂).
    const double t = 80.0 / d.x();
    const Vec3 r = kLaser + t * d;
    const double w = radius_m(b, t);
    const double phi_S = E / (units::kPi * w * w) * 1e-4 * d.x();
    const double cm = rig.materials.at("aluminium").coupling->cm_Ns_J(phi_S, pulse);
    const Vec3 dL = r.cross(Vec3(cm * E, 0.0, 0.0));

    const SpotImpulse s = trace_spot(*rig.scene, rig.materials, rig.tracer->bundle().caustic(),
                                     kLaser, d, E);
    ASSERT_TRUE(s.front && s.irradiable);
    EXPECT_LE((s.delta_L_B_kgm2_s - dL).norm(), 1e-9 * dL.norm()) << "pixel " << u << "," << v;
    EXPECT_NEAR(s.phi_S_J_cm2, phi_S, 1e-9 * phi_S);
    // The float maps hold the same numbers to float precision.
    const size_t i = static_cast<size_t>(k);
    EXPECT_NEAR(maps.Ly[i], dL.y(), 1e-6 * dL.norm());
    EXPECT_NEAR(maps.Lz[i], dL.z(), 1e-6 * dL.norm());
    EXPECT_EQ(maps.Lx[i], 0.0f);  // r × (Δp ∥ x̂) has no x component
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

TEST(MeritMaps, PlateMapsAreLinearInThePixelOffsets) {
  // Ly = r_z Δp_x and Lz = −r_y Δp_x; on the plate r = 80·(tan-plane offset), and Δp_x
  // varies < 1e-4 relative (cos i ≥ 0.99996 at 9 mrad off axis, c_m flat near its peak).
  Rig rig(test::plate(kHy, kHz));
  const MeritMaps maps = render(rig, 64);
  const int c = maps.n / 2;
  const size_t kc = static_cast<size_t>(maps.index(c, c));
  ASSERT_TRUE(maps.valid[kc]);
  const double dp_x = -maps.Lz[kc] / maps.hit_B_m[kc].y();  // from the central pixel
  for (int k = 0; k < maps.n * maps.n; ++k) {
    if (!maps.valid[static_cast<size_t>(k)]) continue;
    const int u = k % maps.n, v = k / maps.n;
    const double s1 = (u + 0.5 - 0.5 * maps.n) * maps.pixel_pitch_rad;
    const double s2 = (v + 0.5 - 0.5 * maps.n) * maps.pixel_pitch_rad;
    // e1 = −ŷ, e2 = −ẑ for a laser on −x: y = −80 s1, z = −80 s2 on the plate.
    EXPECT_NEAR(maps.Lz[static_cast<size_t>(k)], 80.0 * s1 * dp_x, 1e-4 * 80 * kHy * dp_x);
    EXPECT_NEAR(maps.Ly[static_cast<size_t>(k)], -80.0 * s2 * dp_x, 1e-4 * 80 * kHy * dp_x);
  }
}

TEST(MeritMaps, ValidMaskIsThePlatesProjection) {
  Rig rig(test::plate(kHy, kHz));
  const int n = 64;
  const MeritMaps maps = render(rig, n);
  // A pixel sees the plate iff its tan-plane offset s satisfies |80 s| ≤ half-size.
  auto expected = [&](double half) {
    int count = 0;
    for (int u = 0; u < n; ++u) count += std::abs((u + 0.5 - 0.5 * n) * maps.pixel_pitch_rad) * 80.0 <= half;
    return count;
  };
  int cols = 0, rows = 0, total = 0;
  for (int u = 0; u < n; ++u) {
    bool any = false;
    for (int v = 0; v < n; ++v) any |= maps.valid[static_cast<size_t>(maps.index(u, v))] != 0;
    cols += any;
  }
  for (int v = 0; v < n; ++v) {
    bool any = false;
    for (int u = 0; u < n; ++u) any |= maps.valid[static_cast<size_t>(maps.index(u, v))] != 0;
    rows += any;
  }
  for (uint8_t x : maps.valid) total += x;
  const int ec = expected(kHy), er = expected(kHz);
  EXPECT_NEAR(cols, ec, 1);
  EXPECT_NEAR(rows, er, 1);
  EXPECT_GE(total, (ec - 1) * (er - 1));
  EXPECT_LE(total, (ec + 1) * (er + 1));
  // Upright picture: top rows see +z, right columns see −y (view from −x, z up).
  const size_t top_right = static_cast<size_t>(maps.index(n / 2 + 10, n / 2 - 8));
  ASSERT_TRUE(maps.valid[top_right]);
  EXPECT_GT(maps.hit_B_m[top_right].z(), 0.0);
  EXPECT_LT(maps.hit_B_m[top_right].y(), 0.0);
  // Field of view: half-angle asin(R/d)·1.05 with R = |(0, hy, hz)|.
  const double half = std::asin(std::hypot(kHy, kHz) / 80.0) * 1.05;
  EXPECT_NEAR(maps.pixel_pitch_rad, 2.0 * std::tan(half) / n, 1e-15);
}

TEST(MeritMaps, TopHatSpotEqualsTheFullBeamTracer) {
  // A top-hat beam has the uniform fluence E/(π w²) = Φ_rep over its disc, and on a flat
  // face the lever arm is linear across the spot, so one ray predicts the full beam.
  physics::BeamConfig b = test::beam(4000);
  b.profile = physics::ProfileKind::kTopHat;
  Rig rig(test::plate(kHy, kHz), b);
  const MeritMaps maps = render(rig, 64);
  for (auto [u, v] : {std::pair{20, 30}, std::pair{40, 25}, std::pair{33, 40}}) {
    const size_t k = static_cast<size_t>(maps.index(u, v));
    ASSERT_TRUE(maps.valid[k]);
    trace::PulseInput p;
    p.laser_position_N_m = kLaser;
    p.aim_dir_N = maps.direction_N(u, v);
    const trace::PulseOutput full = rig.tracer->fire(p);
    const SpotImpulse s = trace_spot(*rig.scene, rig.materials, rig.tracer->bundle().caustic(),
                                     kLaser, p.aim_dir_N, rig.pulse_energy_J());
    EXPECT_LE((full.delta_L_B_kgm2_s - s.delta_L_B_kgm2_s).norm(),
              1e-3 * s.delta_L_B_kgm2_s.norm());
    EXPECT_NEAR(full.energy_on_target_J, rig.pulse_energy_J(), 1e-9);
  }
}

bool same_bytes(const auto& a, const auto& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

TEST(MeritMaps, IndependentOfTheThreadCount) {
  Rig rig(test::box(Vec3(0.5, 0.7, 0.4)));
  const Quat q(Eigen::AngleAxisd(0.4, Vec3::UnitZ()) * Eigen::AngleAxisd(0.3, Vec3::UnitX()));
  MeritMaps serial;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    serial = render(rig, 48, kFom1, q);
  }
  const MeritMaps parallel = render(rig, 48, kFom1, q);
  EXPECT_TRUE(same_bytes(serial.Lx, parallel.Lx));
  EXPECT_TRUE(same_bytes(serial.Lz, parallel.Lz));
  EXPECT_TRUE(same_bytes(serial.merit, parallel.merit));
  EXPECT_TRUE(same_bytes(serial.valid, parallel.valid));
}

TEST(MeritMaps, LaserInsideTheBoundingSphereIsRefused) {
  EXPECT_THROW(view_half_angle_rad(2.0, Vec3(-1.5, 0.0, 0.0)), std::invalid_argument);
  EXPECT_NEAR(view_half_angle_rad(1.0, Vec3(-2.0, 0.0, 0.0)), units::kPi / 6.0 * 1.05, 1e-15);
}


// An expression finite on the load-time grid (E = 0 and E = 1000 J) but NaN for every real
// pulse energy in between: the first valid pixel, in index order, stops the render.
TEST(MeritMaps, NanMeritAtRunTimeIsAnErrorNamingThePixel) {
  Rig rig(test::plate(kHy, kHz));
  const char* expr = "Lz + sqrt(E*(E-1000))";
  const MeritExpression grid_checked(expr);  // accepted at load
  const int n = 16;
  const MeritMaps ok = render(rig, n);
  int k = 0;
  while (k < n * n && !ok.valid[static_cast<size_t>(k)]) ++k;
  ASSERT_LT(k, n * n);
  const int u = k % n, v = k / n;
  const double E = rig.pulse_energy_J();
  const SpotImpulse s = trace_spot(*rig.scene, rig.materials, rig.tracer->bundle().caustic(),
                                   kLaser, ok.direction_N(u, v), E);
  const Vec3& dL = s.delta_L_B_kgm2_s;
  const MeritVariables at{dL.x(), dL.y(), dL.z(), dL.norm(), E, s.cos_i, s.phi_S_J_cm2,
                          0.0, 0.0, 0.0};
  try {
    render(rig, n, expr);
    FAIL() << "a NaN merit was masked";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "merit expression: evaluates to nan at " + describe_merit_variables(at) +
                  " (a pulse aimed at pixel (" + std::to_string(u) + ", " + std::to_string(v) +
                  ") of the 16x16 merit map; the load-time test covers only the low, zero and "
                  "high end of each variable's range, and a merit must be a finite number "
                  "wherever a pulse can land):\n  Lz + sqrt(E*(E-1000))");
  }
}

}  // namespace
}  // namespace despin::optimise
