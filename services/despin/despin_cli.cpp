// despin: the front door. Each subcommand lives in its own cmd_*.cpp.
#include "despin_cli.hpp"

#include <functional>

#include "cli_common.hpp"

int despin::cli::despin_main(int argc, char** argv) {
  CLI::App app{"despin: digital twin for laser-ablative de-spinning of space debris"};
  app.require_subcommand(1);
  std::function<int()> run;
  despin::cli::add_check_command(app, run);
  despin::cli::add_laser_budget_command(app, run);
  despin::cli::add_pulse_command(app, run);
  despin::cli::add_inspect_mesh_command(app, run);
  despin::cli::add_run_command(app, run);
  despin::cli::add_campaign_command(app, run);
  despin::cli::add_compare_command(app, run);
  despin::cli::add_report_command(app, run);
  despin::cli::add_topology_command(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return run ? run() : 2;
}
