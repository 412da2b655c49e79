#include "mission/runs/response_model.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>
#include <sstream>

#include "forecast/code_version.hpp"
#include "forecast/response_builder.hpp"
#include "mission/cores/core_configs.hpp"
#include "mission/runs/run_stopped.hpp"
#include "scenario/fnv_hash.hpp"

namespace despin::mission {
namespace {

std::string file_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string shape_text(const ResponseModelOptions& o) {
  char b[200];
  std::snprintf(b, sizeof b, "azimuth %d roll_step %.17g elevation_step %.17g", o.azimuth_nodes, o.roll_step_rad,
                o.elevation_step_rad);
  const std::string frame = o.spin_frame.key_text();  // "" for S = B: those keys stay as they were
  return frame.empty() ? std::string(b) : std::string(b) + " " + frame;
}

bool same_spec(const forecast::ResponseGridSpec& a, const forecast::ResponseGridSpec& b) {
  return a.azimuth_nodes == b.azimuth_nodes && a.elevation_nodes == b.elevation_nodes &&
         a.elevation_min_rad == b.elevation_min_rad && a.elevation_max_rad == b.elevation_max_rad;
}

}  // namespace

forecast::TieSectors tie_with_rings() {
  constexpr double kDeg = M_PI / 180.0;
  return {16, 0.0005 * kDeg, 0.02 * kDeg, M_SQRT2, 0.5 * kDeg, true};
}

std::vector<forecast::Lattice> growing_lattices(int coarse_azimuth_nodes) {
  constexpr double kDeg = M_PI / 180.0;
  std::vector<forecast::Lattice> l = ResponseModelOptions{}.lattices;
  l.push_back({2000, 1000, true, 4.0 * kDeg, 0.6});
  l.push_back({4000, 2000, true, 8.0 * kDeg, 0.6});
  for (size_t i = 1; i < l.size(); ++i) l[i].azimuth_nodes = coarse_azimuth_nodes;
  return l;
}

std::string default_response_cache_dir() {
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x != nullptr && *x != '\0') return std::string(x) + "/despin";
  if (const char* h = std::getenv("HOME"); h != nullptr && *h != '\0') return std::string(h) + "/.cache/despin";
  return "";
}

forecast::CacheKey response_cache_key(const scenario::LoadedScenario& scn, const ResponseModelOptions& o) {
  scenario::LoadedScenario copy = scn;
  copy.proto.clear_run();
  // The grid depends on the body rates only through merits that read them (wx, wy, wz).
  static const std::regex rates(R"((^|[^A-Za-z0-9_])w[xyz]?($|[^A-Za-z0-9_]))");
  if (!std::regex_search(scn.proto.optimiser().merit_expression(), rates)) {
    copy.proto.mutable_target()->clear_spin();
    copy.proto.mutable_target()->clear_initial_attitude();
  }
  std::string text = scenario::resolved_text(copy);
  text += "\n";
  text += shape_text(o);
  text += "\nmesh " + file_bytes(scn.proto.target().mesh_path());
  text += "\nmaterials " + file_bytes(scn.proto.material_library_path());
  return {scenario::fnv1a_64_hex(text), forecast::response_code_version()};
}

forecast::ResponseGridSpec response_cell_spec(const ResponseModelOptions& o, int j) {
  const double el = (j + 0.5) * o.elevation_step_rad;  // RollModel::cell_elevation_rad
  return {o.azimuth_nodes, 1, el, el};
}

namespace {

std::string response_cell_file(const scenario::LoadedScenario& scn, const ResponseModelOptions& o,
                               const std::string& cell_name) {
  std::string name = scn.proto.name().empty() ? "scenario" : scn.proto.name();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  }
  return o.cache_dir + "/" + name + "-" + response_cache_key(scn, o).scenario_hash + "-" + cell_name + ".grid";
}

}  // namespace

std::string response_cell_path(const scenario::LoadedScenario& scn, const ResponseModelOptions& o, int k, int j) {
  return response_cell_file(scn, o, "roll" + std::to_string(k) + "-el" + std::to_string(j));
}

std::string response_tie_cell_name(int m, int ring, int sectors) {
  const std::string name = "tie" + std::to_string(m) + "of" + std::to_string(sectors);
  return ring == 0 ? name : name + "-ring" + std::to_string(ring);
}

forecast::SpinFrame response_spin_frame(const scenario::LoadedScenario& scn, const TargetModel& model) {
  return forecast::spin_frame_for(model.inertia_B_kgm2(), scn.initial_state.omega_BN_B);
}

ResponseModel open_response_model(const scenario::LoadedScenario& scn, const TargetModel& model,
                                  const ResponseModelOptions& o) {
  ResponseModel m;
  m.key = response_cache_key(scn, o);
  m.cache_dir = o.cache_dir;
  // One optimiser per building thread (a cell's nodes are shared out among them).
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const size_t threads = o.build_threads > 0 ? static_cast<size_t>(o.build_threads) : hw;
  auto optimisers = std::make_shared<std::vector<std::unique_ptr<optimise::AimOptimiser>>>();
  for (size_t t = 0; t < threads; ++t) {
    optimisers->push_back(
        std::make_unique<optimise::AimOptimiser>(model.scene(), scn.materials, model.tracer(), optimiser_config(scn)));
  }
  auto stats = m.stats;
  stats->build_threads = static_cast<int>(threads);
  const forecast::CacheKey key = m.key;
  // A cell named `name` (its file: <scenario name>-<key>-<name>.grid, its key the scenario's +
  // "-<name><key_extra>"), posed at roll_rad and el_rad, of `nodes` azimuth nodes: loaded from the
  // cache or built and stored.
  auto load_or_build = [&scn, &model, o, optimisers, stats, key](const std::string& name, const std::string& key_extra,
                                                                 double roll_rad, double el_rad, int nodes) {
    auto note = [&](const std::string& s) {
      if (o.note) o.note(s);
    };
    const std::string path = o.cache_dir.empty() ? "" : response_cell_file(scn, o, name);
    const forecast::CacheKey cell_key{key.scenario_hash + "-" + name + key_extra, key.code_version};
    const forecast::ResponseGridSpec spec{nodes, 1, el_rad, el_rad};
    int* count = &stats->built;
    if (!path.empty()) {
      forecast::CacheRead read = forecast::read_response_cache(path, cell_key);
      if (read.status == forecast::CacheStatus::kLoaded && same_spec(read.grid->spec(), spec)) {
        ++stats->loaded;
        return std::move(*read.grid);
      }
      if (read.status == forecast::CacheStatus::kStale) count = &stats->rebuilt_stale;
      if (read.status == forecast::CacheStatus::kCorrupt) count = &stats->rebuilt_corrupt;
      if (read.status != forecast::CacheStatus::kMissing) note(read.message + "; rebuilding");
    }
    char what[200];
    std::snprintf(what, sizeof what, "the cell %s at roll %+.4f deg, elevation %+.4f deg (%d nodes)", name.c_str(),
                  roll_rad * 180.0 / M_PI, el_rad * 180.0 / M_PI, nodes);
    const auto stop_requested = [&] { return o.stop_requested != nullptr && o.stop_requested->load(); };
    if (stop_requested()) throw RunStopped("interrupted", std::string("interrupted before building ") + what);
    const int builds = stats->built + stats->rebuilt_stale + stats->rebuilt_corrupt;
    if (o.max_cells_built > 0 && builds >= o.max_cells_built) {
      throw RunStopped("cell_limit", "cell limit: " + std::to_string(builds) + " cells built, " + what +
                                         " would be one more");
    }
    note(std::string("response model: building ") + what);
    const auto t0 = std::chrono::steady_clock::now();
    forecast::BuildContext ctx{&model.tracer(), scn.laser_position_N_m, scn.initial_state.omega_BN_B, roll_rad,
                               o.spin_frame};
    std::vector<optimise::AimOptimiser*> opts;
    for (const auto& p : *optimisers) opts.push_back(p.get());
    // After every node (on every building thread): a stop request ends each thread at its next
    // node; the build rethrows, and the partial grid is dropped here, before the cache is touched.
    const forecast::BuildProgress progress = [&](uint64_t done, uint64_t total) {
      if (stop_requested()) throw RunStopped("interrupted", std::string("interrupted while building ") + what);
      if (o.progress) o.progress(done, total);
    };
    forecast::ResponseGrid grid = [&] {
      try {
        return forecast::build_response_grid(opts, ctx, spec, progress);
      } catch (const RunStopped&) {
        ++stats->abandoned;
        stats->build_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        throw;
      }
    }();
    stats->build_wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++*count;
    if (!path.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(o.cache_dir, ec);
      try {
        forecast::write_response_cache(path, cell_key, grid);
      } catch (const std::exception& e) {
        note(std::string(e.what()) + " (the run goes on without caching this cell)");
      }
    }
    return grid;
  };
  auto make = [load_or_build, o](int k, int j, double roll_rad, double el_rad) {
    return load_or_build("roll" + std::to_string(k) + "-el" + std::to_string(j), "", roll_rad, el_rad,
                         o.azimuth_nodes);
  };
  // A cell of a lattice with its own node count: the count is in its name, file and key.
  auto make_sized = [load_or_build](int k, int j, int nodes, double roll_rad, double el_rad) {
    return load_or_build("roll" + std::to_string(k) + "-el" + std::to_string(j) + "-az" + std::to_string(nodes), "",
                         roll_rad, el_rad, nodes);
  };
  // A tie cell's pose radius is in its key (a cell posed elsewhere is stale), not in its name.
  auto make_tie = [load_or_build, o](int mm, int ring, int sectors, double roll_rad, double el_rad) {
    char r[48];
    std::snprintf(r, sizeof r, "-r%.17g", ring == 0 ? o.tie.pose_radius_rad : std::hypot(roll_rad, el_rad));
    return load_or_build(response_tie_cell_name(mm, ring, sectors), r, roll_rad, el_rad, o.azimuth_nodes);
  };
  m.model = std::make_unique<forecast::RollModel>(o.roll_step_rad, o.elevation_step_rad, scn.laser_position_N_m, make,
                                                   o.lattices);
  m.model->set_spin_frame(o.spin_frame);
  m.model->set_sized_cell_maker(make_sized);
  m.model->set_tie_sectors(o.tie, make_tie);
  return m;
}

}  // namespace despin::mission
