// Stops of a whole de-spin inside a pulse (runs/run_stopped.hpp): a stop request while a
// response-model cell is being built abandons the build — nothing of it reaches the cache — and
// ends the run before that pulse, marked incomplete; a cell limit ends it there with its reason.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>

#include "mission/outputs/capture_outputs.hpp"
#include "mission/runs/capture_run.hpp"
#include "mission/runs/response_model.hpp"

using namespace despin;

namespace {

const std::string kDmsp = std::string(DESPIN_SOURCE_DIR) + "/deploy/scenarios/dmsp-5d2-f11.pbtxt";

struct StopRun {
  scenario::LoadedScenario scn = scenario::load_scenario(kDmsp, {{"run.until_capture", "true"}});
  mission::TargetModel model{scn};
  std::string dir;
  explicit StopRun(const std::string& name) : dir(std::string(testing::TempDir()) + "/despin-stops-" + name) {
    std::filesystem::remove_all(dir);
  }
  ~StopRun() { std::filesystem::remove_all(dir); }
  mission::ResponseModelOptions options() const {
    mission::ResponseModelOptions o;
    o.cache_dir = dir;
    o.azimuth_nodes = 64;
    o.build_threads = 2;  // the stop must end both building threads
    return o;
  }
  mission::CaptureResult run(mission::ResponseModel& rm, const std::atomic<bool>* stop) {
    mission::TwinCore twin(mission::twin_config(scn, model));
    mission::ModelPulseSource source(*rm.model, scn);
    mission::CaptureOptions o;
    o.stop = mission::stop_rule(scn);
    o.stop_requested = stop;
    return mission::run_until_capture(twin, source, scn, o);
  }
  size_t files() const {
    if (!std::filesystem::exists(dir)) return 0;
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
    return n;
  }
};

}  // namespace

TEST(CaptureStops, AStopDuringACellBuildAbandonsTheCellAndEndsTheRunIncomplete) {
  StopRun f("interrupt");
  std::atomic<bool> stop{false};
  uint64_t last_node = 0;
  mission::ResponseModelOptions o = f.options();
  o.stop_requested = &stop;
  o.progress = [&](uint64_t done, uint64_t) {
    last_node = done;
    if (done == 10) stop = true;  // Ctrl-C while the first cell (the start's) builds
  };
  mission::ResponseModel rm = mission::open_response_model(f.scn, f.model, o);
  const mission::CaptureResult r = f.run(rm, &stop);
  EXPECT_EQ(r.stop_reason, "interrupted");
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.pulses, 0u);  // the first pulse needed the cell
  EXPECT_NE(r.stop_detail.find("interrupted while building the cell"), std::string::npos) << r.stop_detail;
  // Each thread ends at its next node, before it reports it: no node after the request.
  EXPECT_EQ(last_node, 10u);
  EXPECT_EQ(rm.stats->abandoned, 1);
  EXPECT_EQ(rm.stats->built, 0);
  EXPECT_EQ(rm.model->cells(), 0u);
  EXPECT_EQ(f.files(), 0u) << "nothing of the abandoned cell in " << f.dir;
  const nlohmann::json j = mission::capture_summary_json(r);
  EXPECT_FALSE(j["complete"].get<bool>());
  EXPECT_EQ(j["stop_reason"], "interrupted");

  // The next run builds its cells whole, stores each (near alignment the start reads the tie
  // cell of each pulse's own offset direction: docs/forecast.md "Near alignment"), and runs on.
  stop = false;
  o.progress = {};
  mission::ResponseModel again = mission::open_response_model(f.scn, f.model, o);
  mission::TwinCore twin(mission::twin_config(f.scn, f.model));
  mission::ModelPulseSource source(*again.model, f.scn);
  mission::CaptureOptions co;
  co.stop = mission::stop_rule(f.scn);
  co.stop.max_pulses = 2048;
  const mission::CaptureResult r2 = mission::run_until_capture(twin, source, f.scn, co);
  EXPECT_EQ(r2.stop_reason, "mission_time_limit");
  EXPECT_GE(again.stats->built, 1);
  EXPECT_EQ(again.stats->abandoned, 0);
  EXPECT_EQ(f.files(), static_cast<size_t>(again.stats->built)) << "one file per cell built, none partial";
}

TEST(CaptureStops, ACellLimitEndsTheRunWithItsReasonAndKeepsTheCellsBuilt) {
  StopRun f("limit");
  mission::ResponseModelOptions o = f.options();
  // One bilinear 0.5° × 0.25° lattice: the aligned start lies between two roll cells (centred
  // at −0.4995° and +0.0005°), so its first pulse reads two cells; the limit allows one.
  o.lattices = {{500, 250, true, 0.0}};
  o.max_cells_built = 1;
  mission::ResponseModel rm = mission::open_response_model(f.scn, f.model, o);
  const mission::CaptureResult r = f.run(rm, nullptr);
  EXPECT_EQ(r.stop_reason, "cell_limit");
  EXPECT_TRUE(r.complete);  // a stop of the run's own rules, not an interruption
  EXPECT_FALSE(r.captured);
  EXPECT_EQ(r.pulses, 0u);
  EXPECT_NE(r.stop_detail.find("cell limit: 1 cells built"), std::string::npos) << r.stop_detail;
  EXPECT_EQ(rm.stats->built, 1);
  EXPECT_EQ(f.files(), 1u);  // the cell built whole is cached
  EXPECT_EQ(mission::capture_summary_json(r)["stop_detail"], r.stop_detail);
}
