// despin check SCENARIO [--set k=v]: validate and print the resolved scenario. It loads the
// scenario and builds the target model (mesh, materials, Embree scene, tracer) exactly as
// `despin run` does, so it refuses what run would refuse.
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "mission/cores/target_model.hpp"

namespace despin::cli {

void add_check_command(CLI::App& app, std::function<int()>& run) {
  auto args = std::make_shared<ScenarioArgs>();
  auto* cmd = app.add_subcommand("check", "validate a scenario file and print it fully resolved");
  args->add_to(*cmd);
  cmd->callback([args, &run] {
    run = [args] {
      return guarded("check", [&] {
        const auto scn = args->load();
        const mission::TargetModel model(scn);
        mission::require_laser_outside_target(scn, model);
        std::cout << "# " << scn.source_path << ": OK (hash " << scn.hash << ")\n"
                  << scenario::resolved_text(scn);
        return 0;
      });
    };
  });
}

}  // namespace despin::cli
