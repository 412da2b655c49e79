// despin compare SCENARIO... --revolutions N [--set k=v]... --out DIR [--until-capture]
// Runs every scenario in-process for N revolutions of its initial spin (in parallel across
// scenarios) and writes DIR/compare.csv, DIR/compare.md and two PNG plots (docs/targets.md).
// With --until-capture each target then runs its whole de-spin from the response model
// (`despin run --until-capture`, docs/forecast.md) into DIR/<target>/, and DIR/capture.md and
// DIR/capture.csv set the simulated de-spin time beside the N-revolution extrapolation.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "cmd_run_capture.hpp"
#include "mission/studies/compare.hpp"
#include "scenario/scenario_defaults.hpp"

namespace despin::cli {

namespace {
struct CompareArgs {
  std::vector<std::string> scenarios;
  std::vector<std::string> sets;
  double revolutions = 1.0;
  std::string out = "out/compare";
  bool until_capture = false;
  CaptureArgs capture;
};

std::string fmt(double v, int digits = 4) {
  std::ostringstream o;
  o << std::setprecision(digits) << v;
  return o.str();
}

// Each target's whole de-spin beside its extrapolation: DIR/capture.md and DIR/capture.csv.
int compare_until_capture(const CompareArgs& a, const std::vector<mission::CompareRow>& rows) {
  std::ostringstream md, csv;
  md << "| target | extrapolated (" << a.revolutions << " rev) [days] | one-revolution extrapolation [days] | "
        "simulated [days] | stop | pulses | energy fired [MJ] | largest model error (ΔL_z) | cells built (loaded) | "
        "wall [s] |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  csv << "target,extrapolated_days,one_revolution_estimate_days,despin_time_days,stop_reason,pulses,"
         "energy_fired_J,max_abs_axial_error,cells_built,cells_loaded,wall_s\n";
  int status = 0;
  for (size_t i = 0; i < a.scenarios.size(); ++i) {
    std::vector<scenario::Override> ov = mission_cycle_overrides();
    for (const auto& s : a.sets) ov.push_back(scenario::parse_override(s));
    const std::string dir = a.out + "/" + rows[i].target;
    ov.push_back({"run.output_dir", dir});
    ov.push_back({"run.until_capture", "true"});
    // As `despin run --until-capture`: a 30-day default safety bound is raised to one year.
    if (scenario::load_scenario(a.scenarios[i], ov).proto.run().max_duration_s() == scenario::defaults::kMaxDuration_s) {
      ov.push_back({"run.max_duration_s", "31536000"});
    }
    const auto scn = scenario::load_scenario(a.scenarios[i], ov);
    std::cerr << "despin compare: " << rows[i].target << ": whole de-spin into " << dir << std::endl;
    const int rc = run_capture(scn, a.capture);
    if (rc != 0) status = rc;
    std::ifstream f(dir + "/summary.json");
    const nlohmann::json j = nlohmann::json::parse(f);
    const double extrapolated = rows[i].summary.despin_time_estimate_days;
    const auto& fe = j["forecast_error"];
    const double err = fe.is_object() && fe.contains("max_abs_axial_error") ? fe["max_abs_axial_error"].get<double>() : -1.0;
    // Cells built this run (stale or corrupt ones rebuilt count too) and loaded from the cache.
    const auto& mj = j["model"];
    const bool has_model = mj.is_object();
    const int built = has_model ? mj["cells_built"].get<int>() + mj["cells_rebuilt_stale"].get<int>() +
                                      mj["cells_rebuilt_corrupt"].get<int>()
                                : 0;
    const int loaded = has_model ? mj["cells_loaded"].get<int>() : 0;
    const std::string cells = has_model ? std::to_string(built) + " (" + std::to_string(loaded) + ")" : "n/a";
    const std::string days = j["despin_time_days"].is_number() ? fmt(j["despin_time_days"].get<double>()) : "";
    md << "| " << rows[i].target << " | " << fmt(extrapolated) << " | " << fmt(j["despin_time_estimate_days"].get<double>())
       << " | " << (days.empty() ? "not captured" : days) << " | " << j["stop_reason"].get<std::string>() << " | "
       << j["pulses"].get<uint64_t>() << " | " << fmt(j["energy_fired_J"].get<double>() / 1e6) << " | "
       << (err >= 0.0 ? fmt(100.0 * err, 3) + " %" : "n/a") << " | " << cells << " | " << fmt(j["wall_s"].get<double>())
       << " |\n";
    csv << rows[i].target << "," << std::setprecision(17) << extrapolated << ","
        << j["despin_time_estimate_days"].get<double>() << "," << days << "," << j["stop_reason"].get<std::string>()
        << "," << j["pulses"].get<uint64_t>() << "," << j["energy_fired_J"].get<double>() << ","
        << (err >= 0.0 ? std::to_string(err) : "") << "," << (has_model ? std::to_string(built) : "") << ","
        << (has_model ? std::to_string(loaded) : "") << "," << j["wall_s"].get<double>() << "\n";
    if (!j["complete"].get<bool>()) break;  // interrupted: what ran is written
  }
  std::ofstream(a.out + "/capture.md") << md.str();
  std::ofstream(a.out + "/capture.csv") << csv.str();
  std::cout << md.str() << "written to " << a.out << "/capture.md\n";
  return status;
}
}  // namespace

void add_compare_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand(
      "compare", "run several targets for N revolutions each; table (CSV + Markdown) and plots");
  cmd->add_option("SCENARIO", a->scenarios, "scenario files (.pbtxt)")->required();
  cmd->add_option("--revolutions", a->revolutions, "revolutions of each target's initial spin")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--set", a->sets, "override PATH=VALUE for every scenario (repeatable)");
  cmd->add_option("--out", a->out, "output folder: compare.csv, compare.md, compare_*.png")
      ->capture_default_str();
  cmd->add_flag("--until-capture", a->until_capture,
                "then run each target's whole de-spin from the response model (despin run --until-capture) "
                "into OUT/<target>/; OUT/capture.md and capture.csv beside the extrapolation");
  cmd->add_option("--model-cache", a->capture.model_cache, "--until-capture: response model cache folder");
  cmd->add_option("--exact-windows", a->capture.exact_windows, "--until-capture: exact windows per target")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->callback([a, &run] {
    run = [a] {
      return guarded("compare", [&] {
        mission::CompareConfig cfg;
        cfg.scenario_paths = a->scenarios;
        for (const auto& s : a->sets) cfg.overrides.push_back(scenario::parse_override(s));
        cfg.revolutions = a->revolutions;
        const auto rows = mission::run_compare(cfg);
        mission::write_compare_outputs(rows, a->out);
        std::cout << mission::compare_markdown(rows) << "written to " << a->out << "\n";
        if (!a->until_capture) return 0;
        a->capture.no_plots = false;
        return compare_until_capture(*a, rows);
      });
    };
  });
}

}  // namespace despin::cli
