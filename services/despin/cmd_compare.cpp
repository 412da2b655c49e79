// despin compare SCENARIO... --revolutions N [--set k=v]... --out DIR [--until-capture]
// Runs every scenario in-process for N revolutions of its initial spin (in parallel across
// scenarios) and writes DIR/compare.csv, DIR/compare.md and two PNG plots (docs/targets.md).
// With --until-capture each target then runs its whole de-spin from the response model
// (`despin run --until-capture`, docs/forecast.md) into DIR/<target>/, and DIR/capture.md and
// DIR/capture.csv set the simulated de-spin time beside the N-revolution extrapolation.
// Ctrl-C during the whole de-spins: the target's summary of what ran, capture.md/csv of the
// targets so far, exit 130.
#include <atomic>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "cmd_run_capture.hpp"
#include "kit/stop_signals.hpp"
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
  // --until-capture: a target whose N-revolution extrapolation needs at most this many pulses
  // runs the exact cycle instead of the model (docs/targets.md: ≈ 5 min at 600 pulses/s).
  uint64_t exact_below_pulses = 200000;
  CompareArgs() { capture.max_cells = 150; }  // a catalogue run ends: ≈ 150 × 2–8 s of cell builds per target at most
};

// The exact cycle for a target the extrapolation says is captured within `limit` pulses; its
// mission time is then bounded by twice that many pulses (an extrapolation of a fraction of a
// revolution can be far off, and an exact pulse costs ~1000 times a model pulse).
bool runs_exact(const mission::CompareRow& row, uint64_t limit) {
  const double days = row.summary.despin_time_estimate_days;
  return limit > 0 && days >= 0.0 && days * 86400.0 * row.rep_rate_hz <= static_cast<double>(limit);
}

std::string fmt(double v, int digits = 4) {
  std::ostringstream o;
  o << std::setprecision(digits) << v;
  return o.str();
}

// Each target's whole de-spin beside its extrapolation: DIR/capture.md and DIR/capture.csv.
int compare_until_capture(const CompareArgs& a, const std::vector<mission::CompareRow>& rows,
                          const std::atomic<bool>& stop) {
  std::ostringstream md, csv;
  md << "| target | extrapolated (" << a.revolutions << " rev) [days] | one-revolution extrapolation [days] | "
        "simulated [days] | pulses from | stop | lowest rate [°/s] (day) | pulses | energy fired [MJ] | "
        "largest model error (ΔL_z) | cells built (loaded) | wall [s] |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  csv << "target,extrapolated_days,one_revolution_estimate_days,despin_time_days,pulse_source,stop_reason,"
         "min_rate_deg_s,min_rate_day,pulses,"
         "energy_fired_J,max_abs_axial_error,cells_built,cells_loaded,wall_s\n";
  int status = 0;
  for (size_t i = 0; i < a.scenarios.size(); ++i) {
    std::vector<scenario::Override> ov = mission_cycle_overrides();
    for (const auto& s : a.sets) ov.push_back(scenario::parse_override(s));
    const std::string dir = a.out + "/" + rows[i].target;
    ov.push_back({"run.output_dir", dir});
    ov.push_back({"run.until_capture", "true"});
    CaptureArgs c = a.capture;
    c.exact = runs_exact(rows[i], a.exact_below_pulses);
    const double max_s = scenario::load_scenario(a.scenarios[i], ov).proto.run().max_duration_s();
    if (c.exact) {
      // A spin that stops falling is seen within a quarter of the extrapolated de-spin time (the
      // axisymmetric targets spin up again once their spin axis has turned about the symmetry
      // axis: docs/targets.md), not after the model runs' whole day.
      c.stall_window_s = 0.25 * rows[i].summary.despin_time_estimate_days * 86400.0;
      const double bound_s = 2.0 * static_cast<double>(a.exact_below_pulses) / rows[i].rep_rate_hz;
      if (max_s == scenario::defaults::kMaxDuration_s || bound_s < max_s) {
        ov.push_back({"run.max_duration_s", std::to_string(bound_s)});
      }
    } else if (max_s == scenario::defaults::kMaxDuration_s) {
      // As `despin run --until-capture`: a 30-day default safety bound is raised to one year.
      ov.push_back({"run.max_duration_s", "31536000"});
    }
    const auto scn = scenario::load_scenario(a.scenarios[i], ov);
    std::cerr << "despin compare: " << rows[i].target << ": whole de-spin " << (c.exact ? "(exact cycle: " : "(model")
              << (c.exact ? fmt(rows[i].summary.despin_time_estimate_days * 86400.0 * rows[i].rep_rate_hz, 3) +
                                " pulses extrapolated, at most " + std::to_string(a.exact_below_pulses) + ")"
                          : ")")
              << " into " << dir << std::endl;
    const int rc = run_capture(scn, c, stop);
    if (rc != 0) status = rc;
    std::ifstream f(dir + "/summary.json");
    const nlohmann::json j = nlohmann::json::parse(f);
    const double extrapolated = rows[i].summary.despin_time_estimate_days;
    // (j is const: operator[] on a key it lacks is undefined, hence value() and contains().)
    const nlohmann::json fe = j.value("forecast_error", nlohmann::json());
    const double err = fe.is_object() && fe.value("count", 0) > 0 && fe.contains("max_abs_axial_error")
                           ? fe["max_abs_axial_error"].get<double>()
                           : -1.0;  // no window ran (--exact, --exact-windows 0, an early stop)
    // Cells built this run (stale or corrupt ones rebuilt count too) and loaded from the cache;
    // an --exact run has no model block.
    const nlohmann::json mj = j.value("model", nlohmann::json());
    const bool has_model = mj.is_object();
    const int built = has_model ? mj["cells_built"].get<int>() + mj["cells_rebuilt_stale"].get<int>() +
                                      mj["cells_rebuilt_corrupt"].get<int>()
                                : 0;
    const int loaded = has_model ? mj["cells_loaded"].get<int>() : 0;
    const std::string cells = has_model ? std::to_string(built) + " (" + std::to_string(loaded) + ")" : "n/a";
    const std::string days = j["despin_time_days"].is_number() ? fmt(j["despin_time_days"].get<double>()) : "";
    const std::string source = j["pulse_source"].get<std::string>();
    // The closest approach to capture (a target that spins up again: docs/targets.md).
    const double min_rate = j.value("min_rate_deg_s", -1.0), min_day = j.value("min_rate_day", -1.0);
    // null when less than a revolution ran (an interrupted run) or the spin did not decrease
    const auto& est = j["despin_time_estimate_days"];
    const std::string one_rev = est.is_number() ? fmt(est.get<double>()) : "";
    const std::string one_rev_csv = est.is_number() ? fmt(est.get<double>(), 17) : "";
    md << "| " << rows[i].target << " | " << fmt(extrapolated) << " | " << (one_rev.empty() ? "n/a" : one_rev)
       << " | " << (days.empty() ? "not captured" : days) << " | " << source << " | "
       << j["stop_reason"].get<std::string>() << " | " << fmt(min_rate) << " (" << fmt(min_day, 3) << ") | "
       << j["pulses"].get<uint64_t>() << " | " << fmt(j["energy_fired_J"].get<double>() / 1e6) << " | "
       << (err >= 0.0 ? fmt(100.0 * err, 3) + " %" : "n/a") << " | " << cells << " | " << fmt(j["wall_s"].get<double>())
       << " |\n";
    csv << rows[i].target << "," << std::setprecision(17) << extrapolated << ","
        << one_rev_csv << "," << days << "," << source << ","
        << j["stop_reason"].get<std::string>() << "," << min_rate << "," << min_day
        << "," << j["pulses"].get<uint64_t>() << "," << j["energy_fired_J"].get<double>() << ","
        << (err >= 0.0 ? std::to_string(err) : "") << "," << (has_model ? std::to_string(built) : "") << ","
        << (has_model ? std::to_string(loaded) : "") << "," << j["wall_s"].get<double>() << "\n";
    if (!j["complete"].get<bool>()) {  // interrupted: what ran is written
      md << "\nInterrupted (Ctrl-C) in " << rows[i].target << "'s de-spin: its row is what ran; the targets after it did not run.\n";
      break;
    }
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
  cmd->add_option("--max-cells", a->capture.max_cells,
                  "--until-capture: per target, stop (stop_reason cell_limit) rather than build more response-model "
                  "cells than this in its run (0: no limit)")
      ->check(CLI::Range(0, 1000000))->capture_default_str();
  cmd->add_option("--exact-below-pulses", a->exact_below_pulses,
                  "--until-capture: a target the extrapolation captures within this many pulses runs the exact cycle "
                  "(its mission time bounded by twice as many); 0: the model for every target")
      ->capture_default_str();
  cmd->callback([a, &run] {
    run = [a] {
      // Before the first stage's TBB threads exist, so that only the waiting thread gets SIGINT
      // (a thread made earlier would take it with the default action and end the process).
      // Without --until-capture Ctrl-C keeps its default action (the runs are short).
      std::atomic<bool> stop{false};
      std::optional<services::StopSignals> signals;
      if (a->until_capture) signals.emplace([&](int) { stop = true; });
      return guarded("compare", [&] {
        mission::CompareConfig cfg;
        cfg.scenario_paths = a->scenarios;
        for (const auto& s : a->sets) cfg.overrides.push_back(scenario::parse_override(s));
        cfg.revolutions = a->revolutions;
        const auto rows = mission::run_compare(cfg);
        mission::write_compare_outputs(rows, a->out);
        std::cout << mission::compare_markdown(rows) << "written to " << a->out << "\n";
        if (!a->until_capture) return 0;
        if (stop) {  // the first stage is not interruptible: it ends, its outputs are written
          std::cerr << "despin compare: interrupted; " << a->out << "/compare.md holds the first stage, no whole de-spin ran"
                    << std::endl;
          return 130;
        }
        a->capture.no_plots = false;
        return compare_until_capture(*a, rows, stop);
      });
    };
  });
}

}  // namespace despin::cli
