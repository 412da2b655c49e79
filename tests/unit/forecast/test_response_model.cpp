// A scenario's response model (runs/response_model.hpp): each cell built once and cached,
// reused, rebuilt when the cache is stale (another code version) or damaged, and keyed only by
// what the grid depends on (not the run block, not the initial spin for a merit without body
// rates).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "forecast/code_version.hpp"
#include "mission/runs/response_model.hpp"

using namespace despin;

namespace {

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

mission::ResponseModelOptions small(const std::string& dir, std::vector<std::string>* notes) {
  mission::ResponseModelOptions o;
  o.cache_dir = dir;
  o.azimuth_nodes = 16;
  // A 0.05° unit lattice (cells a few units apart then differ at 16 nodes), its coarse lattice
  // 10 × 5 units.
  o.roll_step_rad = o.elevation_step_rad = 0.05 * M_PI / 180.0;
  o.lattices = {{1, 1, false, 0.0}, {10, 5, true, 0.1 * M_PI / 180.0}};
  o.note = [notes](const std::string& s) { notes->push_back(s); };
  return o;
}

}  // namespace

TEST(ResponseModel, BuiltOnceThenLoadedStaleAndCorruptCachesAreRebuilt) {
  const std::string dir = testing::TempDir() + "despin_response_model";
  std::filesystem::remove_all(dir);
  const auto scn = scenario::load_scenario(kDmsp);
  const mission::TargetModel model(scn);
  std::vector<std::string> notes;
  const auto o = small(dir, &notes);

  // Cell (2, 1) (centred at roll +0.125°, elevation +0.075°): built, then written.
  struct Got {
    forecast::ResponseGrid grid;
    mission::ResponseModelStats stats;
  };
  auto get = [&] {
    mission::ResponseModel m = mission::open_response_model(scn, model, o);
    forecast::ResponseGrid g = m.model->cell(2, 1);
    return Got{g, *m.stats};
  };
  const std::string path = mission::response_cell_path(scn, o, 2, 1);
  const Got built = get();
  EXPECT_EQ(built.stats.built, 1);
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_EQ(mission::response_cache_key(scn, o).code_version, forecast::response_code_version());

  const Got loaded = get();
  EXPECT_EQ(loaded.stats.loaded, 1);
  EXPECT_EQ(loaded.stats.built, 0);
  for (int i = 0; i < 16; ++i) {
    EXPECT_EQ(loaded.grid.node(i, 0).delta_L_B_kgm2_s, built.grid.node(i, 0).delta_L_B_kgm2_s);
  }
  EXPECT_DOUBLE_EQ(built.grid.spec().elevation_min_rad, 1.5 * 0.05 * M_PI / 180.0);
  // Roll and elevation are part of the pose: cell (2, 1) is neither (0, 1) nor (2, 0).
  mission::ResponseModel m0 = mission::open_response_model(scn, model, o);
  double differ_roll = 0.0, differ_el = 0.0;
  for (int i = 0; i < 16; ++i) {
    const Vec3 b = built.grid.node(i, 0).delta_L_B_kgm2_s;
    differ_roll = std::max(differ_roll, (m0.model->cell(0, 1).node(i, 0).delta_L_B_kgm2_s - b).norm());
    differ_el = std::max(differ_el, (m0.model->cell(2, 0).node(i, 0).delta_L_B_kgm2_s - b).norm());
  }
  EXPECT_GT(differ_roll, 0.0);
  EXPECT_GT(differ_el, 0.0);

  // Another code version wrote the file: stale, rebuilt, never used.
  forecast::ResponseGrid other(mission::response_cell_spec(o, 1));
  forecast::write_response_cache(path, {mission::response_cache_key(scn, o).scenario_hash + "-roll2-el1", "model1-another"},
                                 other);
  notes.clear();
  const Got stale = get();
  EXPECT_EQ(stale.stats.rebuilt_stale, 1);
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes.front().find("model1-another"), std::string::npos) << notes.front();
  EXPECT_EQ(stale.grid.node(3, 0).delta_L_B_kgm2_s, built.grid.node(3, 0).delta_L_B_kgm2_s);

  // A damaged file: a clear message naming it, then rebuilt.
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('\x5a');
  }
  notes.clear();
  const Got corrupt = get();
  EXPECT_EQ(corrupt.stats.rebuilt_corrupt, 1);
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes.front().find(path), std::string::npos) << notes.front();
  EXPECT_NE(notes.front().find("checksum mismatch"), std::string::npos) << notes.front();
  EXPECT_EQ(corrupt.grid.node(5, 0).delta_L_B_kgm2_s, built.grid.node(5, 0).delta_L_B_kgm2_s);
  EXPECT_EQ(get().stats.loaded, 1);
  std::filesystem::remove_all(dir);
}

TEST(ResponseModel, KeyedByWhatTheGridDependsOn) {
  mission::ResponseModelOptions spec;
  spec.azimuth_nodes = 16;
  const auto base = scenario::load_scenario(kDmsp);
  const auto key = mission::response_cache_key(base, spec).scenario_hash;
  // The run block and (for FOM_2, which reads no body rates) the initial spin: same grid.
  EXPECT_EQ(mission::response_cache_key(scenario::load_scenario(kDmsp, {{"run.seed", "7"}, {"run.output_dir", "x"}}), spec)
                .scenario_hash, key);
  EXPECT_EQ(mission::response_cache_key(scenario::load_scenario(kDmsp, {{"target.spin.period_s", "15.2"}}), spec)
                .scenario_hash, key);
  // The laser, the optimiser and the grid's shape: another grid.
  EXPECT_NE(mission::response_cache_key(scenario::load_scenario(kDmsp, {{"laser.pulse_energy_J", "0.5"}}), spec)
                .scenario_hash, key);
  EXPECT_NE(mission::response_cache_key(scenario::load_scenario(kDmsp, {{"optimiser.candidates", "4"}}), spec)
                .scenario_hash, key);
  mission::ResponseModelOptions other = spec;
  other.azimuth_nodes = 17;
  EXPECT_NE(mission::response_cache_key(base, other).scenario_hash, key);
  other = spec;
  other.roll_step_rad *= 2.0;
  EXPECT_NE(mission::response_cache_key(base, other).scenario_hash, key);
  other = spec;
  other.elevation_step_rad *= 2.0;
  EXPECT_NE(mission::response_cache_key(base, other).scenario_hash, key);
  // A merit that reads the body rates depends on the spin.
  const auto w = {scenario::Override{"optimiser.merit_expression", "1e-3*Lz*wz"}};
  auto w2 = std::vector<scenario::Override>(w);
  w2.push_back({"target.spin.period_s", "15.2"});
  EXPECT_NE(mission::response_cache_key(scenario::load_scenario(kDmsp, w), spec).scenario_hash,
            mission::response_cache_key(scenario::load_scenario(kDmsp, w2), spec).scenario_hash);
}
