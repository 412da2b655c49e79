// The response model of a scenario, built cell by cell and cached (docs/forecast.md): the
// forecast::RollModel whose cells (grids over the view's azimuth in B at one roll about the
// line of sight and one view elevation) come from the scenario's own optimiser and tracer,
// each stored in CACHE_DIR/<scenario name>-<key>-roll<k>-el<j>.grid when first built and loaded
// from there by later runs. The key hashes what a cell depends on — the resolved scenario
// without its run block (and without the initial spin and attitude unless the merit reads the
// body rates), the mesh and material-library files, the azimuth nodes and the roll and
// elevation steps — plus the code version of the physics sources; a cell of a lattice with its
// own azimuth node count is roll<k>-el<j>-az<n> (forecast::Lattice::azimuth_nodes). A file with another code
// version is stale and rebuilt; a damaged file is reported and rebuilt; an unwritable cache
// folder is reported and the run goes on.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "forecast/response_cache.hpp"
#include "forecast/roll_model.hpp"
#include "mission/cores/target_model.hpp"
#include "scenario/scenario_loader.hpp"

namespace despin::mission {

struct ResponseModelOptions {
  std::string cache_dir;  // empty: no cache (build every cell)
  // 1021 azimuth nodes (0.35°, incommensurate with common pulse counts per revolution); cells on
  // a 0.001° lattice of roll and view elevation, centred half a unit off its lines (docs/forecast.md,
  // "The adaptive lattice" and "The model's honesty": DMSP's transverse ΔL per revolution moves by
  // up to 0.8 % of |ΔL| per 0.001° of attitude).
  int azimuth_nodes = 1021;
  double roll_step_rad = 0.001 * M_PI / 180.0;
  double elevation_step_rad = 0.001 * M_PI / 180.0;
  // The lookup lattices, by the attitude's sweep over the last revolution: while it holds still
  // (roll and elevation within 0.1°) the 0.001° cell nearest the revolution's centre, pinned while
  // that centre stays within 0.0006° (every component of ΔL per revolution within 1 % of |ΔL| at
  // DMSP's start and halved spin, where the nearest 0.05° cell was 8 % off across); while it
  // nutates, bilinear 0.5° roll × 0.25° elevation cells, which the sweep averages over (a fine
  // lattice over a ±1.5° nutation would be thousands of cells). Not part of the cache key: the
  // cells are the same.
  std::vector<forecast::Lattice> lattices = {{1, 1, false, 0.0}, {500, 250, true, 0.1 * M_PI / 180.0}};
  // Within 0.001° of the aligned attitude a pulse on a hold lattice reads the cell of its own
  // offset's direction, one of 16 sectors, each posed 0.0005° out along the sector's middle
  // (forecast::TieSectors; docs/forecast.md, "Near alignment"). The cells answer within 0.3 % of
  // |ΔL| per component out to 0.019° (DMSP's exact windows), but a larger read radius costs
  // lattice cells in a whole run (the nutation and L settle on its edge). The pose radius and
  // the sectors are part of each tie cell's key; the read radius is not (the cells are the same).
  // tie_with_rings() below follows the exact cycle's nutation instead, at a cost in cells.
  forecast::TieSectors tie = {16, 0.0005 * M_PI / 180.0, 0.001 * M_PI / 180.0};
  // The frame the model measures its angles in (forecast/spin_frame.hpp; part of the cache key
  // unless S = B): response_spin_frame(scn, model) for a scenario's own spin axis.
  forecast::SpinFrame spin_frame;
  int build_threads = 0;  // optimisers building a cell in parallel; 0: one per hardware thread
  std::function<void(uint64_t done, uint64_t total)> progress;  // while a cell builds
  std::function<void(const std::string&)> note;                 // cache messages for the user
  // Ctrl-C: polled before a cell is built and after every node of it; once set, the build is
  // abandoned (nothing of it is stored) and mission::RunStopped("interrupted") thrown.
  const std::atomic<bool>* stop_requested = nullptr;
  // > 0: building more than this many cells in one run (loaded ones do not count) throws
  // mission::RunStopped("cell_limit") instead (a target whose attitude keeps moving onto new cells).
  int max_cells_built = 0;
};

struct ResponseModelStats {
  int loaded = 0, built = 0, rebuilt_stale = 0, rebuilt_corrupt = 0;  // lattice and tie cells
  int abandoned = 0;  // builds cut short by a stop request (not stored)
  double build_wall_s = 0.0;
  int build_threads = 1;
};

struct ResponseModel {
  std::unique_ptr<forecast::RollModel> model;
  forecast::CacheKey key;
  std::string cache_dir;  // empty without a cache
  std::shared_ptr<ResponseModelStats> stats = std::make_shared<ResponseModelStats>();
};

// The tie sectors read within 0.02° of alignment and continued in rings √2 apart out to 0.5°,
// read bilinear while the attitude circles alignment (docs/forecast.md, "Around alignment: tie
// rings"): within 0.5 % of |ΔL| per component in DMSP's exact windows at 0.3° and 0.5° of
// nutation, where the coarse lattice is 2 % off, and in every window of a whole run to day 29;
// such a run follows the nutation the exact cycle pumps, and then needs hundreds of coarse cells
// (`despin run --tie-rings`). Each cell's pose is part of its key; the radii are not.
forecast::TieSectors tie_with_rings();

// The lookup lattices of a --tie-rings run, growing with the sweep (docs/forecast.md, "Growing
// lattices"): the default two (the 0.001° hold cell; bilinear 0.5° × 0.25° from a 0.1° sweep, out
// to 4°), then bilinear 2° × 1° from a 4° sweep and 4° × 2° from 8°, each of those two kept
// while the sweep stays above 0.6 of its threshold. Their cells are lattice cells (k, j) like any
// other: the same content whichever lattice reads them, so the lattices are not in the cache key.
// coarse_azimuth_nodes > 0: the cells of lattices 1–3 have that many azimuth nodes (their own
// cells, "-az<n>" in name and key), not the model's.
std::vector<forecast::Lattice> growing_lattices(int coarse_azimuth_nodes = 0);

// The default cache folder: $XDG_CACHE_HOME/despin, else $HOME/.cache/despin, else "".
std::string default_response_cache_dir();

forecast::CacheKey response_cache_key(const scenario::LoadedScenario& scn, const ResponseModelOptions& options);
// The grid shape of cell j (one elevation node at its centre, (j + ½) · elevation_step_rad).
forecast::ResponseGridSpec response_cell_spec(const ResponseModelOptions& options, int j);
// The file of cell (k, j).
std::string response_cell_path(const scenario::LoadedScenario& scn, const ResponseModelOptions& options, int k, int j);
// The name of tie sector m's cell in ring `ring` in its file and key: "tie<m>of<sectors>", and
// "-ring<ring>" after it beyond the tie disk (ring ≥ 1).
std::string response_tie_cell_name(int m, int ring, int sectors);

// The scenario's spin frame: the principal axis nearest the initial L (forecast/spin_frame.hpp).
forecast::SpinFrame response_spin_frame(const scenario::LoadedScenario& scn, const TargetModel& model);

// Keeps references to scn and model (they must outlive the result); builds nothing yet.
ResponseModel open_response_model(const scenario::LoadedScenario& scn, const TargetModel& model,
                                  const ResponseModelOptions& options);

}  // namespace despin::mission
