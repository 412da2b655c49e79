// Shared pieces of the despin front-door commands: scenario loading with --set overrides,
// and the one-message-and-non-zero-exit error edge.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "scenario/scenario_loader.hpp"

namespace despin::cli {

// Options every scenario-taking command has: SCENARIO and repeated --set path=value.
struct ScenarioArgs {
  std::string path;
  std::vector<std::string> sets;
  void add_to(CLI::App& cmd);
  // Loads the scenario with `first` (defaults a command chooses, which --set may change), the
  // --set overrides, then `extra` (e.g. from --pulses).
  scenario::LoadedScenario load(const std::vector<scenario::Override>& extra = {},
                                const std::vector<scenario::Override>& first = {}) const;
};

// Runs `body`, turning any exception into "despin <cmd>: <message>" on stderr and exit 1.
int guarded(const std::string& command, const std::function<int()>& body);

std::string format_vec(const Vec3& v, const char* fmt = "%.6g");

// Commands: each registers its subcommand and sets `run` to its action.
void add_check_command(CLI::App& app, std::function<int()>& run);
void add_laser_budget_command(CLI::App& app, std::function<int()>& run);
void add_pulse_command(CLI::App& app, std::function<int()>& run);
void add_inspect_mesh_command(CLI::App& app, std::function<int()>& run);
void add_run_command(CLI::App& app, std::function<int()>& run);
void add_campaign_command(CLI::App& app, std::function<int()>& run);
void add_compare_command(CLI::App& app, std::function<int()>& run);
void add_report_command(CLI::App& app, std::function<int()>& run);
void add_topology_command(CLI::App& app, std::function<int()>& run);

}  // namespace despin::cli
