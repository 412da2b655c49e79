#include "mission/studies/compare.hpp"

#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "mission/runs/inproc_run.hpp"
#include "mission/outputs/mission_outputs.hpp"
#include "plot/line_plot.hpp"

namespace despin::mission {
namespace {

std::string num(double v, const char* fmt = "%.17g") {
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

CompareRow run_one(const std::string& path, const CompareConfig& cfg) {
  const scenario::LoadedScenario scn = scenario::load_scenario(path, cfg.overrides);
  const TargetModel model(scn);
  StopRule stop = stop_rule(scn);
  const double w0 = scn.initial_state.omega_BN_B.norm();
  if (!(w0 > 0.0))
    throw std::invalid_argument("compare: " + path + ": the target is not spinning (|omega| = 0)");
  stop.until_capture = false;
  stop.max_pulses = static_cast<uint64_t>(
      std::max<long long>(1, std::llround(cfg.revolutions * 2.0 * M_PI / w0 * scn.rep_rate_hz)));
  const RunResult res = run_inproc(scn, model, stop, scn.proto.run().seed());

  CompareRow row;
  row.target = scn.proto.target().name();
  row.scenario_path = scn.source_path;
  row.pulses = res.records.size();
  row.pulse_energy_J = scn.beam.pulse_energy_J;
  row.rep_rate_hz = scn.rep_rate_hz;
  row.capture_rate_deg_s = scn.proto.run().capture_rate_deg_s();
  row.summary = summarise(res.records, res.summary_inputs);
  const MissionSummary& s = row.summary;
  if (s.despin_time_estimate_days >= 0.0 && s.sim_time_s > 0.0)
    row.energy_to_capture_J = s.energy_fired_J / s.sim_time_s * s.despin_time_estimate_days * 86400.0;
  return row;
}

}  // namespace

std::vector<CompareRow> run_compare(const CompareConfig& cfg) {
  if (cfg.scenario_paths.empty()) throw std::invalid_argument("compare: no scenario given");
  if (!(cfg.revolutions > 0.0) || !std::isfinite(cfg.revolutions))
    throw std::invalid_argument("compare: --revolutions = " + num(cfg.revolutions, "%g") +
                                ": allowed range (0, inf)");
  for (const auto& p : cfg.scenario_paths) scenario::load_scenario(p, cfg.overrides);  // all valid?
  std::vector<CompareRow> rows(cfg.scenario_paths.size());
  tbb::parallel_for(size_t{0}, rows.size(),
                    [&](size_t i) { rows[i] = run_one(cfg.scenario_paths[i], cfg); });
  return rows;
}

const char* const kCompareCsvHeader =
    "target,pulses,pulses_fired,pulses_held,sim_time_s,revolutions,pulse_energy_J,rep_rate_hz,"
    "initial_L_kgm2_s,capture_L_kgm2_s,capture_rate_deg_s,delta_L_z_per_rev_kgm2_s,"
    "despin_time_estimate_days,energy_fired_J,energy_on_target_J,energy_to_capture_J,"
    "mean_power_W,mean_power_fired_W,max_transverse_rate_deg_s";

std::string compare_csv(const std::vector<CompareRow>& rows) {
  std::ostringstream o;
  o << kCompareCsvHeader << "\n";
  for (const auto& r : rows) {
    const MissionSummary& s = r.summary;
    o << r.target << "," << r.pulses << "," << s.pulses_fired << "," << s.pulses_held << ","
      << num(s.sim_time_s) << "," << num(s.revolutions) << "," << num(r.pulse_energy_J) << ","
      << num(r.rep_rate_hz) << "," << num(s.initial_L_kgm2_s) << "," << num(s.capture_L_kgm2_s)
      << "," << num(r.capture_rate_deg_s) << "," << num(s.delta_L_z_per_rev_kgm2_s) << ","
      << (s.despin_time_estimate_days >= 0.0 ? num(s.despin_time_estimate_days) : "") << ","
      << num(s.energy_fired_J) << "," << num(s.energy_on_target_J) << ","
      << (r.energy_to_capture_J >= 0.0 ? num(r.energy_to_capture_J) : "") << ","
      << num(s.mean_power_W) << "," << num(s.mean_power_fired_W) << ","
      << num(s.max_transverse_rate_deg_s) << "\n";
  }
  return o.str();
}

std::string compare_markdown(const std::vector<CompareRow>& rows) {
  std::ostringstream o;
  o << "| target | pulses (held) | L0 [kg m²/s] | L capture [kg m²/s] | ΔL_z / rev [g m²/s] "
       "| de-spin estimate [days] | energy to capture [MJ] | mean power [W] "
       "| max transverse rate [°/s] |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    const MissionSummary& s = r.summary;
    o << "| " << r.target << " | " << r.pulses << " (" << s.pulses_held << ") | "
      << num(s.initial_L_kgm2_s, "%.4g") << " | " << num(s.capture_L_kgm2_s, "%.4g") << " | "
      << num(1e3 * s.delta_L_z_per_rev_kgm2_s, "%.4g") << " | "
      << (s.despin_time_estimate_days >= 0.0 ? num(s.despin_time_estimate_days, "%.4g") : "none")
      << " | " << (r.energy_to_capture_J >= 0.0 ? num(1e-6 * r.energy_to_capture_J, "%.4g") : "none")
      << " | " << num(s.mean_power_W, "%.4g") << " | " << num(s.max_transverse_rate_deg_s, "%.3g")
      << " |\n";
  }
  return o.str();
}

void write_compare_outputs(const std::vector<CompareRow>& rows, const std::string& out_dir) {
  std::filesystem::create_directories(out_dir);
  write_file_atomically(out_dir + "/compare.csv", compare_csv(rows));
  write_file_atomically(out_dir + "/compare.md", compare_markdown(rows));
  plot::LinePlot days{"De-spin time estimate per target", "target (order of the table)",
                      "days (log10)", {}, 1000, 600};
  plot::LinePlot dl{"Delta L_z per revolution / L0 per target", "target (order of the table)",
                    "1e-6 per revolution", {}, 1000, 600};
  plot::Series sd{"log10(de-spin days)", {}, {}, 0x1f77b4, true};
  plot::Series sl{"dL_z/rev / L0", {}, {}, 0xd62728, true};
  for (size_t i = 0; i < rows.size(); ++i) {
    const MissionSummary& s = rows[i].summary;
    if (s.despin_time_estimate_days > 0.0) {
      sd.x.push_back(static_cast<double>(i + 1));
      sd.y.push_back(std::log10(s.despin_time_estimate_days));
    }
    if (s.initial_L_kgm2_s > 0.0) {
      sl.x.push_back(static_cast<double>(i + 1));
      sl.y.push_back(1e6 * s.delta_L_z_per_rev_kgm2_s / s.initial_L_kgm2_s);
    }
  }
  days.series.push_back(sd);
  dl.series.push_back(sl);
  plot::write_png(days, out_dir + "/compare_despin_days.png");
  plot::write_png(dl, out_dir + "/compare_delta_L.png");
}

}  // namespace despin::mission
