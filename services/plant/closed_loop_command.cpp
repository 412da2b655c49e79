#include "closed_loop_command.hpp"

#include <filesystem>
#include <iostream>

#include "mission/estimation/estimator_config.hpp"
#include "mission/runs/inproc_run.hpp"
#include "mission/outputs/mission_outputs.hpp"
#include "mission/outputs/mission_summary.hpp"
#include "mission/outputs/resync_outputs.hpp"
#include "scenario/scenario_loader.hpp"

namespace despin::services {

int run_closed_loop_command(const ClosedLoopOptions& o) {
  std::vector<scenario::Override> ov;
  for (const auto& s : o.sets) ov.push_back(scenario::parse_override(s));
  const scenario::LoadedScenario scn = scenario::load_scenario(o.scenario, ov);
  if (mission::resync_policy(scn) == mission::ResyncPolicy::kNone)
    throw std::runtime_error(o.scenario + ": resync.policy is none (or the resync block is absent); "
                             "the closed loop needs RESYNC_RESET or RESYNC_FILTER");
  const std::string out = o.out_dir.empty() ? scn.proto.run().output_dir() : o.out_dir;
  std::filesystem::create_directories(out);
  const mission::TargetModel model(scn);
  const auto result = mission::run_inproc(scn, model, mission::stop_rule(scn), scn.proto.run().seed());
  nlohmann::json summary = mission::to_json(mission::summarise(result.records, result.summary_inputs));
  summary["resync"] = mission::resync_json(result.resync, result.resync_stats);
  mission::write_summary_json(summary, out + "/summary.json");
  mission::write_pulses_csv(result.records, out + "/pulses.csv");
  mission::write_resync_csv(result.resync, out + "/resync.csv");
  mission::write_resync_plots(result.resync, result.resync_stats.true_coupling_scale, out);
  const auto& r = summary["resync"];
  std::cout << "closed loop: " << result.resync.size() << " pulses, rate error "
            << r.value("final_rate_error_rel", 0.0) << ", k = " << r.value("final_coupling_scale", 0.0)
            << " ± " << r.value("final_coupling_scale_sigma", 0.0) << " (true "
            << result.resync_stats.true_coupling_scale << "), accepted " << r["accepted"] << ", rejected "
            << r["rejected"] << "; outputs in " << out << std::endl;
  return 0;
}

}  // namespace despin::services
