// despin compare SCENARIO... --revolutions N [--set k=v]... --out DIR
// Runs every scenario in-process for N revolutions of its initial spin (in parallel across
// scenarios) and writes DIR/compare.csv, DIR/compare.md and two PNG plots (docs/targets.md).
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "mission/studies/compare.hpp"

namespace despin::cli {

namespace {
struct CompareArgs {
  std::vector<std::string> scenarios;
  std::vector<std::string> sets;
  double revolutions = 1.0;
  std::string out = "out/compare";
};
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
        return 0;
      });
    };
  });
}

}  // namespace despin::cli
