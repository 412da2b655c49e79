// Tie rings (forecast::TieSectors, docs/forecast.md "Around alignment: tie rings"): beyond the tie
// disk the sectors continue in rings of geometric width; ring i ≥ 1 of sector m is posed at
// R g^(i − ½) along the sector's middle, and a pulse beyond the disk reads bilinear in (direction,
// log radius) between the four ring cells around its offset. ModelPulseSource reads the rings on
// the revolutions whose attitude circles around alignment (the revolution's centre nearer to
// alignment than the last revolution swept), on any lattice; a still attitude off alignment
// keeps its pinned cell.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "forecast/response_builder.hpp"
#include "mission/runs/pulse_sources.hpp"
#include "mission/runs/response_model.hpp"

using namespace despin;

namespace {

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";
constexpr double kDeg = M_PI / 180.0;

// A model whose lattice cells and tie/ring cells are grids of one constant response: ΔL_B =
// (m, ring, 1) for the cell of sector m in ring `ring`, (k, j, −1) for lattice cell (k, j).
struct Made {
  std::set<std::pair<int, int>> lattice, tie;
  std::map<std::pair<int, int>, std::pair<double, double>> pose;  // (m, ring) → (roll, el)
};

forecast::ResponseGrid constant(double x, double y, double z) {
  forecast::ResponseGrid g({8, 1, 0.0, 0.0});
  for (int i = 0; i < 8; ++i) {
    g.node(i, 0).delta_L_B_kgm2_s = {x, y, z};
    g.node(i, 0).fired = 1.0;
  }
  return g;
}

forecast::RollModel make_model(Made& made, const forecast::TieSectors& tie) {
  const mission::ResponseModelOptions o;
  forecast::RollModel m(o.roll_step_rad, o.elevation_step_rad, {-80.0, 0.0, 0.0},
                        [&made](int k, int j, double, double) {
                          made.lattice.insert({k, j});
                          return constant(k, j, -1.0);
                        },
                        o.lattices);
  m.set_tie_sectors(tie, [&made](int s, int ring, int, double roll, double el) {
    made.tie.insert({s, ring});
    made.pose[{s, ring}] = {roll, el};
    return constant(s, ring, 1.0);
  });
  return m;
}

forecast::ViewAngles offset(double r_deg, double theta_deg) {
  return {Vec3::UnitX(), r_deg * kDeg * std::cos(theta_deg * kDeg), r_deg * kDeg * std::sin(theta_deg * kDeg)};
}

}  // namespace

TEST(TieRings, RingsArePosedAtTheGeometricMiddleAndReadBilinearInDirectionAndLogRadius) {
  const forecast::TieSectors tie = mission::tie_with_rings();
  ASSERT_EQ(tie.sectors, 16);
  ASSERT_GT(tie.ring_ratio, 1.0);
  ASSERT_TRUE(tie.interpolate_rings);
  Made made;
  forecast::RollModel m = make_model(made, tie);
  const double R = tie.read_radius_rad / kDeg, g = tie.ring_ratio;
  // Ring index: 0 within the disk, i for [R g^(i−1), R g^i).
  EXPECT_EQ(m.tie_ring(offset(0.999 * R, 10.0)), 0);
  EXPECT_EQ(m.tie_ring(offset(1.001 * R, 10.0)), 1);
  EXPECT_EQ(m.tie_ring(offset(R * g * 1.001, 10.0)), 2);
  EXPECT_EQ(m.tie_ring(offset(R * g * g * 0.999, 10.0)), 2);
  EXPECT_TRUE(m.in_rings(offset(0.999 * tie.outer_radius_rad / kDeg, 0.0)));
  EXPECT_FALSE(m.in_rings(offset(1.001 * tie.outer_radius_rad / kDeg, 0.0)));
  // At a node (sector 2's middle, ring 3's pose radius) exactly that cell answers.
  const double r3 = R * std::pow(g, 2.5);
  forecast::PulseResponse p = m.at_tie(offset(r3, 2.5 * 22.5), 0);
  EXPECT_NEAR(p.delta_L_B_kgm2_s.x(), 2.0, 1e-9);
  EXPECT_NEAR(p.delta_L_B_kgm2_s.y(), 3.0, 1e-9);
  const auto [roll, el] = made.pose.at({2, 3});
  EXPECT_NEAR(std::hypot(roll, el) / kDeg, r3, 1e-12);
  EXPECT_NEAR(std::atan2(el, roll) / kDeg, 2.5 * 22.5, 1e-9);
  // A quarter of the way to sector 3's middle and halfway (in log radius) to ring 4.
  p = m.at_tie(offset(r3 * std::sqrt(g), 2.75 * 22.5), 0);
  EXPECT_NEAR(p.delta_L_B_kgm2_s.x(), 2.25, 1e-9);
  EXPECT_NEAR(p.delta_L_B_kgm2_s.y(), 3.5, 1e-9);
  EXPECT_TRUE(made.tie.count({3, 4}));
  // Across direction 0: between sector 15 and sector 0 (periodic).
  p = m.at_tie(offset(r3, 0.0), 0);
  EXPECT_NEAR(p.delta_L_B_kgm2_s.x(), 7.5, 1e-9);  // half of 15 and half of 0
  // Within the disk: the tie cell of the offset's own sector, ring 0, no blending.
  p = m.at_tie(offset(0.5 * R, 100.0), 0);
  EXPECT_EQ(p.delta_L_B_kgm2_s, Vec3(4.0, 0.0, 1.0));
  // Just outside the disk (below ring 1's pose radius) ring 1 alone answers in radius.
  p = m.at_tie(offset(1.01 * R, 2.5 * 22.5), 0);
  EXPECT_NEAR(p.delta_L_B_kgm2_s.y(), 1.0, 1e-9);
  EXPECT_TRUE(made.lattice.empty());
  const mission::ResponseModelOptions o;
  forecast::RollModel fresh(o.roll_step_rad, o.elevation_step_rad, {-80.0, 0.0, 0.0},
                            [](int, int, double, double) { return constant(0, 0, 0); }, o.lattices);
  auto maker = [](int, int, int, double, double) { return constant(0, 0, 0); };
  forecast::TieSectors bad = tie;
  bad.ring_ratio = 1.0;
  EXPECT_THROW(fresh.set_tie_sectors(bad, maker), std::invalid_argument);
  bad = tie;
  bad.outer_radius_rad = tie.read_radius_rad;
  EXPECT_THROW(fresh.set_tie_sectors(bad, maker), std::invalid_argument);
}

TEST(TieRings, ACirclingAttitudeReadsTheRingsAStillOneOffAlignmentItsPinnedCell) {
  const auto scn = scenario::load_scenario(kDmsp);
  const mission::TargetModel target(scn);
  const mission::TwinConfig cfg = mission::twin_config(scn, target);
  const forecast::TieSectors tie = mission::tie_with_rings();
  auto fly = [&](mission::ModelPulseSource& s, const Vec3& w_B, const Quat& q_BN, int n) {
    mission::TwinConfig c = cfg;
    c.initial.omega_BN_B = w_B;
    c.initial.q_BN = q_BN;
    mission::TwinCore twin(c);
    for (int i = 0; i < n; ++i) {
      s.pulse(twin.state());
      twin.step(Vec3::Zero());
    }
  };
  {
    // z_B cones 0.2° about L along z_N: the offset circles alignment at ≈ 0.2°, the sweep is over
    // 0.1° (the nutating lattice), and every pulse reads the rings, no lattice cell.
    Made made;
    forecast::RollModel m = make_model(made, tie);
    mission::ModelPulseSource s(m, scn, &cfg);
    const double wz = 0.8267, wx = std::tan(0.2 * kDeg) * 460.0 * wz / 1500.0;
    fly(s, {wx, 0.0, wz}, Quat::FromTwoVectors(Vec3(1500.0 * wx, 0.0, 460.0 * wz), Vec3::UnitZ()), 800);
    EXPECT_EQ(s.lattice(), 1u);
    EXPECT_TRUE(made.lattice.empty());
    EXPECT_EQ(m.tie_lookups(), 800u);
    EXPECT_GE(made.tie.size(), 4u);
    for (const auto& [sector, ring] : made.tie) EXPECT_GE(ring, 1) << sector;
  }
  {
    // A flat spin 0.1° off alignment (rolled 0.1°): it holds still, so its pinned lattice cell.
    Made made;
    forecast::RollModel m = make_model(made, tie);
    mission::ModelPulseSource s(m, scn, &cfg);
    fly(s, {0.0, 0.0, 0.8267}, forecast::pose_for_view(Vec3::UnitX(), {-80.0, 0.0, 0.0}, 0.1 * kDeg), 800);
    EXPECT_EQ(s.lattice(), 0u);
    EXPECT_EQ(made.lattice.size(), 1u);
    EXPECT_EQ(m.tie_lookups(), 0u);
  }
}
