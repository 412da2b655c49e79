// The adaptive lattice (docs/forecast.md, "The adaptive lattice"): a model pulse reads the
// nearest fine cell while the attitude holds still and the coarse bilinear cells while it
// sweeps (nutates), chosen from the last revolution's sweep of roll and view elevation
// (before the first revolution, from the coming one propagated torque-free); coarse cells are
// fine cells (shared, built once); and a cell built on two threads equals one built on one.
#include <gtest/gtest.h>

#include <set>

#include "empty_cell_model.hpp"
#include "forecast/response_builder.hpp"
#include "mission/runs/pulse_sources.hpp"
#include "mission/runs/response_model.hpp"

using namespace despin;

namespace {

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";
constexpr double kDeg = M_PI / 180.0;

// A model of empty cells that records which (k, j) were made (empty_cell_model.hpp).
using Recorder = despin::testing::EmptyCellModel;

const std::vector<forecast::Lattice> kDefault = mission::ResponseModelOptions{}.lattices;

// n pulses of a twin started at ω (rad/s, in B), attitude identity, through the source.
void fly(mission::ModelPulseSource& source, const mission::TwinConfig& base, const Vec3& w_B, int n) {
  mission::TwinConfig c = base;
  c.initial.omega_BN_B = w_B;
  mission::TwinCore twin(c);
  for (int i = 0; i < n; ++i) {
    source.pulse(twin.state());
    twin.step(Vec3::Zero());
  }
}

}  // namespace

TEST(LatticeChoice, HoldStillReadsTheNearestFineCellNutatingReadsTheCoarseCells) {
  const auto scn = scenario::load_scenario(kDmsp);
  const mission::TargetModel target(scn);
  const mission::TwinConfig cfg = mission::twin_config(scn, target);
  ASSERT_EQ(kDefault.size(), 2u);
  {
    // A flat spin: the attitude holds still (sweep ≈ 0), lattice 0 from the first pulse; at the
    // aligned attitude the pinned cell is the one centred above it, (0.0005°, 0.0005°).
    Recorder rec;
    forecast::RollModel m = rec.model(kDefault);
    mission::ModelPulseSource s(m, scn, &cfg);
    fly(s, cfg, {0.0, 0.0, 0.8267}, 800);  // two revolutions
    EXPECT_EQ(s.lattice(), 0u);
    EXPECT_LT(s.last_sweep_rad(), 1e-9);
    EXPECT_EQ(m.lookups(1), 0u);
    EXPECT_EQ(rec.made, (std::set<std::pair<int, int>>{{0, 0}}));
  }
  {
    // z_B cones 1.5° about L (ω tilted off z_B): over one spin revolution (0.7 of a nutation
    // cycle: the body nutation rate is ≈ 0.7 |ω| for this inertia) roll and elevation sweep
    // between 1.5° and the cone's 3°; lattice 1 from the first pulse (the look-ahead), every
    // cell on the coarse 500 × 250 sub-lattice (0.5° × 0.25°).
    Recorder rec;
    forecast::RollModel m = rec.model(kDefault);
    mission::ModelPulseSource s(m, scn, &cfg);
    const double wz = 0.0925, wx = std::tan(1.5 * kDeg) * 460.0 * wz / 1500.0;
    fly(s, cfg, {wx, 0.0, wz}, 4000);
    EXPECT_EQ(s.lattice(), 1u);
    EXPECT_GT(s.last_sweep_rad() / kDeg, 1.5);
    EXPECT_LT(s.last_sweep_rad() / kDeg, 3.1);
    EXPECT_EQ(m.lookups(0), 0u);
    EXPECT_GT(rec.made.size(), 4u);
    for (const auto& [k, j] : rec.made) {
      EXPECT_EQ(k % 500, 0) << k;
      EXPECT_EQ(j % 250, 0) << j;
    }
  }
  {
    // A small nutation (0.02°, under the 0.1° sweep) about an attitude on the boundary between
    // two fine cells (roll 0.025°; cells are centred half a unit off: 0.0245°, 0.0255°), across
    // forty of them: one cell for every pulse — the one pinned from the mean —
    // never the two the instantaneous attitude alternates between.
    Recorder rec;
    forecast::RollModel m = rec.model(kDefault);
    mission::ModelPulseSource s(m, scn, &cfg);
    mission::TwinConfig c = cfg;
    const double wz = 0.8267, wx = std::tan(0.02 * kDeg) * 460.0 * wz / 1500.0;
    c.initial.omega_BN_B = {wx, 0.0, wz};
    c.initial.q_BN = forecast::pose_for_view(Vec3::UnitX(), {-80.0, 0.0, 0.0}, 0.025 * kDeg);
    mission::TwinCore twin(c);
    for (int i = 0; i < 1200; ++i) {
      s.pulse(twin.state());
      twin.step(Vec3::Zero());
    }
    EXPECT_EQ(s.lattice(), 0u);
    EXPECT_GT(s.last_sweep_rad(), 0.01 * kDeg);
    EXPECT_LT(m.roll_min_rad(), 0.025 * kDeg);  // the attitude does cross the boundary
    EXPECT_GT(m.roll_max_rad(), 0.025 * kDeg);
    EXPECT_EQ(rec.made.size(), 1u);
    EXPECT_EQ(m.lookups(0), 1200u);
  }
  {
    // Without a twin config (no look-ahead): lattice 0 until a revolution has been seen.
    Recorder rec;
    forecast::RollModel m = rec.model(kDefault);
    mission::ModelPulseSource s(m, scn);
    const double wz = 0.0925, wx = std::tan(1.5 * kDeg) * 460.0 * wz / 1500.0;
    fly(s, cfg, {wx, 0.0, wz}, 100);
    EXPECT_EQ(s.lattice(), 0u);
    fly(s, cfg, {wx, 0.0, wz}, 4000);
    EXPECT_EQ(s.lattice(), 1u);
    EXPECT_EQ(s.switches(), 1u);
  }
}

TEST(LatticeChoice, SweepThresholdsPickTheLastLatticeReached) {
  Recorder rec;
  forecast::RollModel m = rec.model({{1, 1, false, 0.0}, {2, 2, true, 0.1 * kDeg}, {10, 5, true, 0.5 * kDeg}});
  EXPECT_EQ(m.for_sweep(0.0), 0u);
  EXPECT_EQ(m.for_sweep(0.099 * kDeg), 0u);
  EXPECT_EQ(m.for_sweep(0.1 * kDeg), 1u);
  EXPECT_EQ(m.for_sweep(3.0 * kDeg), 2u);
  EXPECT_THROW(rec.model({{1, 1, false, 0.1}, {2, 2, true, 0.0}}), std::invalid_argument);
  EXPECT_THROW(rec.model({{7, 1, false, 0.0}}), std::invalid_argument);  // 7 does not divide 360 000
  EXPECT_THROW(rec.model({}), std::invalid_argument);
}

// Cells are centred half a unit off the lattice's lines, so none is posed at the aligned
// attitude (roll 0, elevation 0: mirror-image aims tie there, docs/forecast.md); the aligned
// attitude reads the cell above it, an attitude just below reads the one below.
TEST(LatticeChoice, CellsAreCentredHalfAUnitOffTheAlignedAttitude) {
  Recorder rec;
  forecast::RollModel m = rec.model(kDefault);
  const double u = m.roll_unit_rad();
  EXPECT_DOUBLE_EQ(m.cell_roll_rad(0), 0.5 * u);
  EXPECT_DOUBLE_EQ(m.cell_roll_rad(-1), -0.5 * u);
  EXPECT_DOUBLE_EQ(m.cell_elevation_rad(2), 2.5 * m.elevation_unit_rad());
  EXPECT_EQ(m.nearest_cell(0.0, 0.0, 0), (std::pair<int, int>{0, 0}));
  EXPECT_EQ(m.nearest_cell(-0.1 * u, 0.3 * u, 0), (std::pair<int, int>{-1, 0}));
  EXPECT_EQ(m.nearest_cell(2.9 * u, -1.2 * u, 0), (std::pair<int, int>{2, -2}));
  // Coarse lattice 1 (500 × 250 units): its nodes sit at (500 k + ½) and (250 j + ½) units.
  EXPECT_EQ(m.nearest_cell(260.0 * u, 120.0 * u, 1), (std::pair<int, int>{500, 0}));
  std::pair<int, int> made;
  forecast::RollModel probe(u, m.elevation_unit_rad(), {-80.0, 0.0, 0.0},
                            [&](int k, int j, double roll, double el) {
                              made = {k, j};
                              EXPECT_DOUBLE_EQ(roll, (k + 0.5) * u);
                              EXPECT_DOUBLE_EQ(el, (j + 0.5) * u);
                              return forecast::ResponseGrid({8, 1, el, el});
                            },
                            kDefault);
  probe.at(forecast::ViewAngles{Vec3::UnitX(), 0.0, 0.0}, 0);
  EXPECT_EQ(made, (std::pair<int, int>{0, 0}));
}

TEST(LatticeChoice, ACellBuiltOnTwoThreadsEqualsOneBuiltOnOne) {
  const auto scn = scenario::load_scenario(kDmsp, {{"optimiser.map_packets", "true"}, {"optimiser.candidate_rays", "1000"},
                                                   {"laser.ray_sampling", "RAY_SAMPLING_EQUAL_ENERGY"},
                                                   {"laser.rays_per_pulse", "8000"}});
  const mission::TargetModel model(scn);
  auto opt = [&] { return optimise::AimOptimiser(model.scene(), scn.materials, model.tracer(), mission::optimiser_config(scn)); };
  optimise::AimOptimiser a = opt(), b = opt();
  const forecast::BuildContext ctx{&model.tracer(), scn.laser_position_N_m, scn.initial_state.omega_BN_B, 0.3 * kDeg, {}};
  const forecast::ResponseGridSpec spec{24, 1, 0.1 * kDeg, 0.1 * kDeg};
  uint64_t calls = 0, last = 0;
  const forecast::ResponseGrid one = forecast::build_response_grid(a, ctx, spec);
  const forecast::ResponseGrid two = forecast::build_response_grid({&a, &b}, ctx, spec, [&](uint64_t d, uint64_t t) {
    ++calls;
    last = std::max(last, d);
    EXPECT_EQ(t, 24u);
  });
  EXPECT_EQ(calls, 24u);
  EXPECT_EQ(last, 24u);
  int fired = 0;
  for (int i = 0; i < 24; ++i) {
    EXPECT_EQ(one.node(i, 0).delta_L_B_kgm2_s, two.node(i, 0).delta_L_B_kgm2_s) << i;
    EXPECT_EQ(one.node(i, 0).energy_on_target_J, two.node(i, 0).energy_on_target_J) << i;
    EXPECT_EQ(one.node(i, 0).fired, two.node(i, 0).fired) << i;
    fired += one.node(i, 0).fired > 0.0;
  }
  EXPECT_GT(fired, 12);
}

// Tie sectors (forecast::TieSectors, docs/forecast.md "Near alignment"): within the read radius
// (0.001°) of the aligned attitude a pulse reads the cell of its own offset's direction (16
// sectors of 22.5°, each cell posed 0.0005° out along its sector's middle), pulse by pulse;
// outside it, the lattices as before. Tie cells are not lattice cells.
TEST(LatticeChoice, NearAlignmentAPulseReadsTheTieCellOfItsOwnOffsetDirection) {
  const auto scn = scenario::load_scenario(kDmsp);
  const mission::TargetModel target(scn);
  const mission::TwinConfig cfg = mission::twin_config(scn, target);
  const forecast::TieSectors tie = mission::ResponseModelOptions{}.tie;
  ASSERT_EQ(tie.sectors, 16);
  Recorder rec;
  forecast::RollModel m = rec.model(kDefault);
  std::set<int> tie_made;
  m.set_tie_sectors(tie, [&](int s, int ring, int n, double roll, double el) {
    EXPECT_EQ(ring, 0);
    EXPECT_EQ(n, 16);
    const double theta = (s + 0.5) * 2.0 * M_PI / 16.0;
    EXPECT_NEAR(roll, tie.pose_radius_rad * std::cos(theta), 1e-18);
    EXPECT_NEAR(el, tie.pose_radius_rad * std::sin(theta), 1e-18);
    tie_made.insert(s);
    return forecast::ResponseGrid({8, 1, el, el});
  });
  const double r = 0.0009 * kDeg;  // within the read radius (0.001°)
  auto at = [&](double deg) { return forecast::ViewAngles{Vec3::UnitX(), r * std::cos(deg * kDeg), r * std::sin(deg * kDeg)}; };
  EXPECT_EQ(m.tie_sector(at(10.0)), 0);
  EXPECT_EQ(m.tie_sector(at(30.0)), 1);
  EXPECT_EQ(m.tie_sector(at(185.0)), 8);
  EXPECT_EQ(m.tie_sector(at(-10.0)), 15);
  EXPECT_TRUE(m.near_tie(at(45.0)));
  EXPECT_FALSE(m.near_tie(forecast::ViewAngles{Vec3::UnitX(), 0.0008 * kDeg, -0.0008 * kDeg}));  // 0.00113°
  // A flat spin whose z_B cones 0.0005° about L along z_N: every pulse is within 0.001° of
  // alignment, and over a revolution (0.29 of a cone turn in N) its offset sweeps ≈ 100° of
  // direction: several tie cells, one per sector met, and no lattice cell.
  mission::ModelPulseSource s(m, scn, &cfg);
  const double wz = 0.8267, wx = std::tan(0.0005 * kDeg) * 460.0 * wz / 1500.0;
  mission::TwinConfig c = cfg;
  c.initial.omega_BN_B = {wx, 0.0, wz};
  c.initial.q_BN = Quat::FromTwoVectors(Vec3(1500.0 * wx, 0.0, 460.0 * wz), Vec3::UnitZ());  // L along z_N
  mission::TwinCore twin(c);
  for (int i = 0; i < 800; ++i) {
    s.pulse(twin.state());
    twin.step(Vec3::Zero());
  }
  EXPECT_EQ(s.lattice(), 0u);
  EXPECT_TRUE(rec.made.empty());
  EXPECT_GE(tie_made.size(), 3u);
  EXPECT_EQ(m.tie_cells(), tie_made.size());
  EXPECT_EQ(m.tie_lookups(), 800u);
  EXPECT_EQ(m.lookups(0), 800u);
  EXPECT_THROW(m.set_tie_sectors(tie, {}), std::logic_error);  // after a cell was built
  Recorder other;
  forecast::RollModel fresh = other.model(kDefault);
  auto maker = [](int, int, int, double, double) { return forecast::ResponseGrid({8, 1, 0.0, 0.0}); };
  EXPECT_THROW(fresh.set_tie_sectors({6, tie.pose_radius_rad, tie.read_radius_rad}, maker), std::invalid_argument);
  EXPECT_THROW(fresh.set_tie_sectors({16, 2.0 * tie.read_radius_rad, tie.read_radius_rad}, maker), std::invalid_argument);
  EXPECT_THROW(fresh.set_tie_sectors(tie, {}), std::invalid_argument);
}
