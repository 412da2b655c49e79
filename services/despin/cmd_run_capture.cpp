#include "cmd_run_capture.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <iostream>
#include <optional>

#include "cli_common.hpp"
#include "forecast/code_version.hpp"
#include "kit/stop_signals.hpp"
#include "mission/outputs/capture_outputs.hpp"
#include "mission/outputs/mission_outputs.hpp"
#include "mission/runs/response_model.hpp"

namespace despin::cli {
namespace {

using Clock = std::chrono::steady_clock;

std::string hms(double s) {
  char b[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) {
    std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, t / 60 % 60);
  } else {
    std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  }
  return b;
}

// A progress bar with ETA on a terminal (stderr); nothing otherwise.
class EtaBar {
 public:
  explicit EtaBar(std::string what) : what_(std::move(what)), tty_(isatty(STDERR_FILENO) != 0) {}
  void show(double fraction, const std::string& detail) {
    if (!tty_) return;
    const auto now = Clock::now();
    if (now - last_ < std::chrono::milliseconds(200) && fraction < 1.0) return;
    last_ = now;
    const double el = std::chrono::duration<double>(now - start_).count();
    const std::string eta = fraction > 1e-4 ? hms(el * (1.0 - fraction) / fraction) : "?";
    const int w = 30, fill = static_cast<int>(fraction * w);
    std::fprintf(stderr, "\r%s [%.*s%*s] %5.1f%% %s  ETA %s   ", what_.c_str(), fill,
                 "##############################", w - fill, "", 100.0 * fraction, detail.c_str(), eta.c_str());
  }
  void done() {
    if (tty_) std::fprintf(stderr, "\n");
  }

 private:
  std::string what_;
  bool tty_;
  Clock::time_point start_ = Clock::now(), last_{};
};

// The lookup lattices (forecast/roll_model.hpp) and how many pulses read each.
nlohmann::json lattices_json(const forecast::RollModel& m) {
  nlohmann::json a = nlohmann::json::array();
  for (size_t i = 0; i < m.lattices(); ++i) {
    const forecast::Lattice& l = m.lattice(i);
    a.push_back({{"roll_step_deg", l.roll_units * m.roll_unit_rad() * 180.0 / M_PI},
                 {"elevation_step_deg", l.elevation_units * m.elevation_unit_rad() * 180.0 / M_PI},
                 {"lookup", l.interpolate ? "bilinear" : "nearest"},
                 {"min_sweep_deg", l.min_sweep_rad * 180.0 / M_PI},
                 {"keep_above_fraction", l.keep_above_fraction},
                 {"azimuth_nodes", l.azimuth_nodes},  // 0: the model's own
                 {"lookups", m.lookups(i)}});
  }
  return a;
}

double peak_rss_MB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux: kB
}

}  // namespace

std::vector<scenario::Override> mission_cycle_overrides() {
  return {{"optimiser.map_packets", "true"},
          {"optimiser.candidate_rays", "1000"},
          {"laser.ray_sampling", "RAY_SAMPLING_EQUAL_ENERGY"},
          {"laser.rays_per_pulse", "8000"}};
}

int run_capture(const scenario::LoadedScenario& scn, const CaptureArgs& a) {
  std::atomic<bool> stop{false};
  // Before any other thread (Embree, TBB) exists, so only the waiting thread gets SIGINT.
  services::StopSignals signals([&](int) { stop = true; });
  return run_capture(scn, a, stop);
}

int run_capture(const scenario::LoadedScenario& scn, const CaptureArgs& a, const std::atomic<bool>& stop) {
  const auto t0 = Clock::now();
  const std::string out_dir = scn.proto.run().output_dir();
  {
    // `despin run` makes it too; `despin compare --until-capture` relies on this (one per target).
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) throw std::runtime_error("run.output_dir = '" + out_dir + "': cannot create: " + ec.message());
  }
  const mission::TargetModel model(scn);
  require_laser_outside_target(scn, model);

  std::optional<mission::ResponseModel> rm;
  mission::ResponseModelOptions mo;
  std::unique_ptr<mission::PulseSource> source;
  if (a.exact) {
    source = std::make_unique<mission::ExactPulseSource>(scn, model, scn.proto.run().seed());
  } else {
    mo.cache_dir = a.no_model_cache ? "" : (a.model_cache.empty() ? mission::default_response_cache_dir() : a.model_cache);
    auto bar = std::make_shared<std::optional<EtaBar>>();
    mo.progress = [bar](uint64_t d, uint64_t t) {
      if (d == 1) bar->emplace("response model cell");
      if (*bar) (*bar)->show(static_cast<double>(d) / t, std::to_string(d) + "/" + std::to_string(t) + " nodes");
      if (d == t && *bar) (*bar)->done();
    };
    mo.note = [](const std::string& s) { std::cerr << "\rdespin run: " << s << std::endl; };
    mo.spin_frame = mission::response_spin_frame(scn, model);
    mo.stop_requested = &stop;
    mo.max_cells_built = a.max_cells;
    if (a.tie_rings) {
      mo.tie = mission::tie_with_rings();
      mo.lattices = mission::growing_lattices(a.coarse_azimuth_nodes);  // the nutation it follows grows to degrees
    }
    rm.emplace(mission::open_response_model(scn, model, mo));
    const mission::TwinConfig cfg = mission::twin_config(scn, model);
    source = std::make_unique<mission::ModelPulseSource>(*rm->model, scn, &cfg);
  }

  mission::TwinCore twin(mission::twin_config(scn, model));
  mission::CaptureOptions o;
  o.stop = mission::stop_rule(scn);
  if (a.stall_window_s > 0.0) o.stall_window_s = a.stall_window_s;
  o.stop_requested = &stop;
  mission::StreamingPulsesCsv csv(out_dir + "/pulses.csv");
  if (a.rows == "per-pulse") {
    o.on_pulse = [&](const mission::PulseRecord& r) { csv.add(r); };
  } else {
    o.on_revolution = [&](const mission::PulseRecord& r) { csv.add(r); };
  }
  std::vector<mission::ExactWindow> windows;
  if (rm && a.exact_windows > 0) {
    for (int i = 0; i < a.exact_windows; ++i) {
      o.window_fractions.push_back(a.exact_windows == 1 ? 0.0 : 0.97 * i / (a.exact_windows - 1));
    }
    o.on_window = [&](const mission::TwinState& s) {
      if (stop) return;
      const auto* ms = dynamic_cast<const mission::ModelPulseSource*>(source.get());
      windows.push_back(mission::run_exact_window(scn, model, *rm->model, s,
                                                  {a.window_samples, scn.proto.run().seed(),
                                                   ms != nullptr ? ms->lattice() : 0}));
      const auto& w = windows.back();
      std::fprintf(stderr, "\rdespin run: exact window at day %.2f (%.2f deg/s, elevation %.4f deg, roll %.4f deg, sweep %.2f deg, "
                   "lattice %d, %d x %llu pulses): model error per component of |dL| x %+.2f %% y %+.2f %% z %+.2f %% "
                   "(axial %+.3f %%), exact phase spread %.2f %%\n",
                   w.start_t_s / 86400.0, w.rate_deg_s, w.view_elevation_deg, w.roll_deg, w.sweep_deg, w.model_lattice,
                   w.phases, static_cast<unsigned long long>(w.pulses_per_phase), 100.0 * w.component_error_N.x(),
                   100.0 * w.component_error_N.y(), 100.0 * w.component_error_N.z(), 100.0 * w.axial_error,
                   100.0 * w.phase_spread);
    };
  }
  EtaBar bar("de-spin");
  o.progress = [&](const mission::CaptureProgress& p) {
    char d[96];
    std::snprintf(d, sizeof d, "day %.2f  %.2f deg/s", p.sim_time_s / 86400.0, p.rate_deg_s);
    bar.show(p.fraction, d);
  };
  const mission::CaptureResult r = mission::run_until_capture(twin, *source, scn, o);
  const auto* model_source = dynamic_cast<const mission::ModelPulseSource*>(source.get());
  const uint64_t model_switches = model_source != nullptr ? model_source->switches() : 0;
  bar.done();
  csv.finish();

  nlohmann::json j = mission::capture_summary_json(r);
  j["scenario"] = scn.source_path;
  j["scenario_hash"] = scn.hash;
  j["mode"] = "inproc";
  j["seed"] = scn.proto.run().seed();
  j["pulse_source"] = a.exact ? "exact" : "model";
  j["rows"] = a.rows;
  j["cycle"] = {{"map_packets", scn.proto.optimiser().map_packets()},
                {"candidate_rays", scn.proto.optimiser().candidate_rays()},
                {"ray_sampling", scenario::RaySampling_Name(scn.proto.laser().ray_sampling())},
                {"rays_per_pulse", scn.proto.laser().rays_per_pulse()}};
  if (rm) {
    const auto& st = *rm->stats;
    const auto& m = *rm->model;
    constexpr double kDeg = 180.0 / M_PI;
    const Vec3 z_S = m.spin_frame().axes_B().col(2), x_S = m.spin_frame().axes_B().col(0);
    j["model"] = {{"cache_dir", rm->cache_dir}, {"key", rm->key.scenario_hash},
                  {"code_version", rm->key.code_version}, {"azimuth_nodes", mo.azimuth_nodes},
                  {"roll_step_deg", m.roll_unit_rad() * kDeg},
                  {"elevation_step_deg", m.elevation_unit_rad() * kDeg}, {"cells", m.cells()},
                  {"cells_loaded", st.loaded}, {"cells_built", st.built},
                  {"cells_rebuilt_stale", st.rebuilt_stale}, {"cells_rebuilt_corrupt", st.rebuilt_corrupt},
                  {"cells_abandoned", st.abandoned}, {"max_cells_built", a.max_cells},
                  {"build_wall_s", st.build_wall_s}, {"build_threads", st.build_threads},
                  {"lattices", lattices_json(m)}, {"lattice_switches", model_switches},
                  {"tie_sectors", {{"sectors", m.tie_sectors().sectors},
                                   {"pose_radius_deg", m.tie_sectors().pose_radius_rad * kDeg},
                                   {"read_radius_deg", m.tie_sectors().read_radius_rad * kDeg},
                                   {"ring_ratio", m.tie_sectors().ring_ratio},
                                   {"outer_radius_deg", m.tie_sectors().outer_radius_rad * kDeg},
                                   {"interpolate_rings", m.tie_sectors().interpolate_rings},
                                   {"cells", m.tie_cells()}, {"lookups", m.tie_lookups()}}},
                  {"roll_range_deg", {m.roll_min_rad() * kDeg, m.roll_max_rad() * kDeg}},
                  {"view_elevation_range_deg", {m.view_elevation_min_rad() * kDeg, m.view_elevation_max_rad() * kDeg}},
                  {"spin_frame_z_S_in_B", {z_S.x(), z_S.y(), z_S.z()}},
                  {"spin_frame_x_S_in_B", {x_S.x(), x_S.y(), x_S.z()}}};
    j["forecast_error"] = mission::forecast_error_json(windows);
  } else {
    j["forecast_error"] = nullptr;  // --exact: every pulse is exact
  }
  j["wall_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
  j["peak_rss_MB"] = peak_rss_MB();
  if (!a.no_plots) mission::write_despin_curve_plot(r, windows, out_dir + "/despin_curve.png");
  mission::write_summary_json(j, out_dir + "/summary.json");
  std::cout << j.dump(2) << std::endl;
  if (!r.complete) {
    std::cerr << "despin run: interrupted" << (r.stop_detail.empty() ? "" : " (" + r.stop_detail + ")") << "; "
              << out_dir << "/summary.json holds what ran (\"complete\": false)" << std::endl;
    return 130;
  }
  if (r.stop_reason == "cell_limit") std::cerr << "despin run: stopped at the " << r.stop_detail << std::endl;
  return 0;
}

}  // namespace despin::cli
