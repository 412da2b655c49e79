// The response model of a scenario, built cell by cell and cached (docs/forecast.md): the
// forecast::RollModel whose cells (grids over the view's azimuth in B at one roll about the
// line of sight and one view elevation) come from the scenario's own optimiser and tracer,
// each stored in CACHE_DIR/<scenario name>-<key>-roll<k>-el<j>.grid when first built and loaded
// from there by later runs. The key hashes what a cell depends on — the resolved scenario
// without its run block (and without the initial spin and attitude unless the merit reads the
// body rates), the mesh and material-library files, the azimuth nodes and the roll and
// elevation steps — plus the code version of the physics sources. A file with another code
// version is stale and rebuilt; a damaged file is reported and rebuilt; an unwritable cache
// folder is reported and the run goes on.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "forecast/response_cache.hpp"
#include "forecast/roll_model.hpp"
#include "mission/cores/target_model.hpp"
#include "scenario/scenario_loader.hpp"

namespace despin::mission {

struct ResponseModelOptions {
  std::string cache_dir;  // empty: no cache (build every slice)
  // 1021 azimuth nodes (0.35°, incommensurate with common pulse counts per revolution);
  // bilinear between cells every 0.5° of roll and 0.25° of view elevation. Mid-cell on DMSP
  // that reads −2 % low; the nearest cell of a 0.05° lattice (roll_step = elevation_step =
  // 0.05°, interpolate = false) reads +0.005 % at the same state, but near capture a nutating
  // DMSP sweeps ±1.5° of roll and elevation each revolution, thousands of such cells
  // (docs/forecast.md, "Cell steps").
  int azimuth_nodes = 1021;
  double roll_step_rad = 0.5 * M_PI / 180.0;
  double elevation_step_rad = 0.25 * M_PI / 180.0;
  bool interpolate = true;  // bilinear between the four cells around; false: the nearest cell
  std::function<void(uint64_t done, uint64_t total)> progress;  // while a cell builds
  std::function<void(const std::string&)> note;                 // cache messages for the user
};

struct ResponseModelStats {
  int loaded = 0, built = 0, rebuilt_stale = 0, rebuilt_corrupt = 0;
  double build_wall_s = 0.0;
};

struct ResponseModel {
  std::unique_ptr<forecast::RollModel> model;
  forecast::CacheKey key;
  std::string cache_dir;  // empty without a cache
  std::shared_ptr<ResponseModelStats> stats = std::make_shared<ResponseModelStats>();
};

// The default cache folder: $XDG_CACHE_HOME/despin, else $HOME/.cache/despin, else "".
std::string default_response_cache_dir();

forecast::CacheKey response_cache_key(const scenario::LoadedScenario& scn, const ResponseModelOptions& options);
// The grid shape of cell j (one elevation node at j · elevation_step_rad).
forecast::ResponseGridSpec response_cell_spec(const ResponseModelOptions& options, int j);
// The file of cell (k, j).
std::string response_cell_path(const scenario::LoadedScenario& scn, const ResponseModelOptions& options, int k, int j);

// Keeps references to scn and model (they must outlive the result); builds nothing yet.
ResponseModel open_response_model(const scenario::LoadedScenario& scn, const TargetModel& model,
                                  const ResponseModelOptions& options);

}  // namespace despin::mission
