// despin-plant: the truth world of closed-loop runs (issue 7). See README.md.
#include <CLI/CLI.hpp>

#include <iostream>

#include "closed_loop_command.hpp"

namespace {
constexpr const char* kHelp = R"(despin-plant: the truth world of closed-loop runs (issue 7, docs/resync.md).

The target as it really is (the scenario's resync.plant overrides: true coupling scale, inertia,
initial rate error) and its sensors (resync.rate / attitude / spin_period: noise, bias, rate,
latency), measuring what happens and publishing RotationMeasurement for the twin.

  closed-loop   the whole closed loop in one process (twin estimator, optimiser, plant),
                writing summary.json, pulses.csv, resync.csv and the convergence plots)";
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{kHelp, "despin-plant"};
  app.require_subcommand(1);
  despin::services::ClosedLoopOptions cl;
  auto* loop = app.add_subcommand("closed-loop", "run the closed loop in one process and write its outputs");
  loop->add_option("--scenario", cl.scenario, "scenario file (.pbtxt) with a resync block")->required();
  loop->add_option("--set", cl.sets, "override a scenario field: path=value (repeatable)");
  loop->add_option("--out", cl.out_dir, "output directory (default: the scenario's run.output_dir)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (loop->parsed()) return despin::services::run_closed_loop_command(cl);
  } catch (const std::exception& e) {
    std::cerr << "despin-plant: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
