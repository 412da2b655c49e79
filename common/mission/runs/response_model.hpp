// The response model of a scenario, built slice by slice and cached (docs/forecast.md): the
// forecast::RollModel whose slices (grids over the view direction in B at one roll about the
// line of sight) come from the scenario's own optimiser and tracer, each stored in
// CACHE_DIR/<scenario name>-<key>-roll<k>.grid when first built and loaded from there by later
// runs. The key hashes what a slice depends on — the resolved scenario without its run block
// (and without the initial spin and attitude unless the merit reads the body rates), the mesh
// and material-library files, the grid's shape and the roll step — plus the code version of
// the physics sources. A file with another code version is stale and rebuilt; a damaged file
// is reported and rebuilt; an unwritable cache folder is reported and the run goes on.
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
  // 1021 azimuth nodes (0.35°, incommensurate with common pulse counts per revolution) on
  // the flat spin's equator; slices every 0.5° of roll (1° left 2.5 % between slices on DMSP).
  forecast::ResponseGridSpec spec{1021, 1, 0.0, 0.0};
  double roll_step_rad = 0.5 * M_PI / 180.0;
  std::function<void(uint64_t done, uint64_t total)> progress;  // while a slice builds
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
// The file of slice k.
std::string response_slice_path(const scenario::LoadedScenario& scn, const ResponseModelOptions& options, int k);

// Keeps references to scn and model (they must outlive the result); builds nothing yet.
ResponseModel open_response_model(const scenario::LoadedScenario& scn, const TargetModel& model,
                                  const ResponseModelOptions& options);

}  // namespace despin::mission
