// The growing lattices of a --tie-rings run (mission::growing_lattices(), docs/forecast.md
// "Growing lattices"): which lattice a sweep history reads — the thresholds (0.1°, 4°, 8°), the
// hysteresis band (a 2° × 1° or 4° × 2° lattice kept while the sweep stays at or above 0.6 of its
// threshold), and that an exact window's model starts from the lattice the mission holds.
#include <gtest/gtest.h>

#include <set>
#include <tuple>
#include <vector>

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

// The lattice read after each revolution of a sweep history (degrees), from lattice 0.
std::vector<size_t> read(const forecast::RollModel& m, const std::vector<double>& sweeps_deg) {
  std::vector<size_t> out;
  size_t in_use = 0;
  for (double s : sweeps_deg) out.push_back(in_use = m.for_sweep(s * kDeg, in_use));
  return out;
}

}  // namespace

TEST(GrowingLattices, StepsThresholdsAndTheHysteresisBand) {
  const std::vector<forecast::Lattice> l = mission::growing_lattices();
  ASSERT_EQ(l.size(), 4u);
  // The first two are the default run's, unchanged (and without hysteresis).
  const std::vector<forecast::Lattice> d = mission::ResponseModelOptions{}.lattices;
  ASSERT_EQ(d.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(l[i].roll_units, d[i].roll_units);
    EXPECT_EQ(l[i].elevation_units, d[i].elevation_units);
    EXPECT_EQ(l[i].interpolate, d[i].interpolate);
    EXPECT_EQ(l[i].min_sweep_rad, d[i].min_sweep_rad);
    EXPECT_EQ(l[i].keep_above_fraction, 1.0);
    EXPECT_EQ(d[i].keep_above_fraction, 1.0);
  }
  EXPECT_FALSE(l[0].interpolate);
  EXPECT_EQ(l[1].roll_units, 500);  // 0.5° × 0.25° on the 0.001° unit lattice
  EXPECT_EQ(l[1].elevation_units, 250);
  EXPECT_EQ(l[2].roll_units, 2000);  // 2° × 1° from a 4° sweep
  EXPECT_EQ(l[2].elevation_units, 1000);
  EXPECT_NEAR(l[2].min_sweep_rad / kDeg, 4.0, 1e-12);
  EXPECT_EQ(l[3].roll_units, 4000);  // 4° × 2° from an 8° sweep
  EXPECT_EQ(l[3].elevation_units, 2000);
  EXPECT_NEAR(l[3].min_sweep_rad / kDeg, 8.0, 1e-12);
  for (size_t i = 1; i < 4; ++i) EXPECT_TRUE(l[i].interpolate);
  EXPECT_EQ(l[2].keep_above_fraction, 0.6);
  EXPECT_EQ(l[3].keep_above_fraction, 0.6);

  Recorder rec;
  const forecast::RollModel m = rec.model(l);
  // Thresholds on the way up, no hysteresis below lattice 2: 0.5° × 0.25° answers every sweep in
  // [0.1°, 4°) until the sweep first reaches 4°.
  EXPECT_EQ(read(m, {0.0999, 0.1001, 3.999, 0.0999, 3.999, 4.0}), (std::vector<size_t>{0, 1, 1, 0, 1, 2}));
  // Lattice 2 is kept down to 0.6 · 4° = 2.4°, then the sweep's own lattice answers again.
  EXPECT_EQ(read(m, {4.0, 3.0, 2.4001, 7.99, 2.3999, 3.999, 4.0}), (std::vector<size_t>{2, 2, 2, 2, 1, 1, 2}));
  // Lattice 3 is kept down to 0.6 · 8° = 4.8°; below it the 4° threshold decides: 2 above 4°,
  // and straight to 1 (or 0) below.
  EXPECT_EQ(read(m, {8.0, 4.8001, 4.7999, 5.0, 8.0, 4.79, 8.0, 1.0, 8.0, 0.05}),
            (std::vector<size_t>{3, 3, 2, 2, 3, 2, 3, 1, 3, 0}));
  // From a lattice not yet held the plain thresholds decide (no hysteresis upward).
  EXPECT_EQ(m.for_sweep(3.0 * kDeg, 1), 1u);
  EXPECT_EQ(m.for_sweep(7.0 * kDeg, 2), 2u);
  EXPECT_EQ(m.for_sweep(9.0 * kDeg, 0), 3u);
  // The default lattices have no band: the same as the plain threshold whatever is held.
  Recorder rec_default;
  const forecast::RollModel md = rec_default.model(d);
  for (double s : {0.0, 0.05, 0.0999, 0.1, 3.0, 9.0}) {
    for (size_t held : {0u, 1u}) EXPECT_EQ(md.for_sweep(s * kDeg, held), md.for_sweep(s * kDeg)) << s;
  }
  // A fraction outside (0, 1] is refused.
  std::vector<forecast::Lattice> bad = l;
  bad[2].keep_above_fraction = 0.0;
  EXPECT_THROW(rec.model(bad), std::invalid_argument);
  bad[2].keep_above_fraction = 1.5;
  EXPECT_THROW(rec.model(bad), std::invalid_argument);
}

// A source fed revolutions that sweep ≈ 3° (z_B coning 2° about L): it reads 0.5° × 0.25° when it
// starts fresh, and 2° × 1° when it starts from the mission's 2° × 1° (an exact window at a state
// whose sweep came down from above 4°: inside the band, the lattice is kept).
TEST(GrowingLattices, ASourceStartedFromAHeldLatticeKeepsItInsideTheBand) {
  const auto scn = scenario::load_scenario(kDmsp);
  const mission::TargetModel target(scn);
  const mission::TwinConfig cfg = mission::twin_config(scn, target);
  const double wz = 0.0925, wx = std::tan(2.0 * kDeg) * 460.0 * wz / 1500.0;
  auto fly = [&](mission::ModelPulseSource& s, int n) {
    mission::TwinConfig c = cfg;
    c.initial.omega_BN_B = {wx, 0.0, wz};
    mission::TwinCore twin(c);
    for (int i = 0; i < n; ++i) {
      s.pulse(twin.state());
      twin.step(Vec3::Zero());
    }
  };
  const std::vector<forecast::Lattice> l = mission::growing_lattices();
  {
    Recorder rec;
    forecast::RollModel m = rec.model(l);
    mission::ModelPulseSource s(m, scn, &cfg);
    fly(s, 8000);  // two revolutions and more
    ASSERT_GT(s.last_sweep_rad() / kDeg, 2.4);
    ASSERT_LT(s.last_sweep_rad() / kDeg, 4.0);
    EXPECT_EQ(s.lattice(), 1u);
    EXPECT_EQ(m.lookups(2), 0u);
    for (const auto& [k, j] : rec.made) {
      EXPECT_EQ(k % 500, 0) << k;
      EXPECT_EQ(j % 250, 0) << j;
    }
  }
  {
    Recorder rec;
    forecast::RollModel m = rec.model(l);
    mission::ModelPulseSource s(m, scn, &cfg, 2);
    fly(s, 8000);
    EXPECT_EQ(s.lattice(), 2u);
    EXPECT_EQ(s.switches(), 0u);
    EXPECT_EQ(m.lookups(1), 0u);
    EXPECT_EQ(m.lookups(2), 8000u);
    EXPECT_GE(rec.made.size(), 2u);
    for (const auto& [k, j] : rec.made) {
      EXPECT_EQ(k % 2000, 0) << k;
      EXPECT_EQ(j % 1000, 0) << j;
    }
  }
}

// Fewer azimuth nodes on the nutating lattices (growing_lattices(n)): their cells are made by the
// sized maker with n nodes and kept apart from the hold lattice's cell of the same (k, j).
TEST(GrowingLattices, CoarseLatticesOfTheirOwnAzimuthNodesHaveCellsOfTheirOwn) {
  const std::vector<forecast::Lattice> l = mission::growing_lattices(509);
  EXPECT_EQ(l[0].azimuth_nodes, 0);
  for (size_t i = 1; i < l.size(); ++i) EXPECT_EQ(l[i].azimuth_nodes, 509) << i;
  for (const forecast::Lattice& d : mission::growing_lattices()) EXPECT_EQ(d.azimuth_nodes, 0);
  const mission::ResponseModelOptions o;
  std::set<std::tuple<int, int, int>> made;  // (k, j, nodes; 0: the plain maker)
  forecast::RollModel m(o.roll_step_rad, o.elevation_step_rad, {-80.0, 0.0, 0.0},
                        [&made](int k, int j, double, double) {
                          made.insert({k, j, 0});
                          return forecast::ResponseGrid({8, 1, 0.0, 0.0});
                        },
                        l);
  // A node of lattice 1 (0.5° × 0.25°: k = 500, j = 250) read on lattice 1 and on lattice 0.
  const forecast::ViewAngles a{Vec3::UnitX(), m.cell_roll_rad(500), m.cell_elevation_rad(250)};
  EXPECT_THROW(m.at(a, 1), std::logic_error);  // no sized maker
  m.set_sized_cell_maker([&made](int k, int j, int nodes, double, double) {
    made.insert({k, j, nodes});
    return forecast::ResponseGrid({nodes, 1, 0.0, 0.0});
  });
  m.at(a, 1);
  m.at(a, 0);
  EXPECT_EQ(made, (std::set<std::tuple<int, int, int>>{{500, 250, 509}, {500, 250, 0}}));
  EXPECT_EQ(m.cells(), 2u);
}
