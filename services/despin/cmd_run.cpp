// despin run SCENARIO --mode inproc: the mission run with its outputs in OUT/.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "mission/inproc_run.hpp"
#include "mission/mission_outputs.hpp"

namespace despin::cli {

namespace {
struct RunArgs {
  ScenarioArgs scenario;
  std::string mode = "inproc";
  uint64_t pulses = 0;
  double revolutions = 0.0, duration_s = 0.0;
  bool until_capture = false;
  uint64_t seed = 0;
  std::string out;
  bool no_plots = false;
};

// A progress bar on a terminal; nothing otherwise.
class ProgressBar {
 public:
  ProgressBar() : tty_(isatty(STDERR_FILENO) != 0) {}
  void operator()(uint64_t done, uint64_t total) {
    if (!tty_ || total == 0) return;
    const int pct = static_cast<int>(100 * done / total);
    if (pct == last_ && done != total) return;
    last_ = pct;
    const int w = 40, fill = pct * w / 100;
    std::fprintf(stderr, "\r[%.*s%*s] %3d%% %llu/%llu pulses", fill,
                 "########################################", w - fill, "", pct,
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total));
    if (done == total) std::fprintf(stderr, "\n");
  }

 private:
  bool tty_;
  int last_ = -1;
};
}  // namespace

void add_run_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "run a de-spin mission and write OUT/summary.json, pulses.csv, plots");
  a->scenario.add_to(*cmd);
  cmd->add_option("--mode", a->mode, "inproc (cores in one process) or distributed (DDS services)")
      ->check(CLI::IsMember({"inproc", "distributed"}));
  auto* g = cmd->add_option_group("stop", "stop condition (default: the scenario's)");
  g->add_option("--pulses", a->pulses, "number of pulse periods");
  g->add_option("--revolutions", a->revolutions, "revolutions of the initial spin");
  g->add_option("--duration", a->duration_s, "simulated seconds");
  g->add_flag("--until-capture", a->until_capture, "until the rate is below the capture rate");
  g->require_option(0, 1);
  cmd->add_option("--seed", a->seed, "random seed (default: the scenario's)");
  cmd->add_option("--out", a->out, "output folder (default: the scenario's run.output_dir)");
  cmd->add_flag("--no-plots", a->no_plots, "skip the PNG plots");
  cmd->callback([a, cmd, &run] {
    run = [a, cmd] {
      return guarded("run", [&] {
        std::vector<scenario::Override> extra;
        if (cmd->count("--pulses")) extra.push_back({"run.pulses", std::to_string(a->pulses)});
        if (cmd->count("--revolutions")) extra.push_back({"run.revolutions", std::to_string(a->revolutions)});
        if (cmd->count("--duration")) extra.push_back({"run.duration_s", std::to_string(a->duration_s)});
        if (a->until_capture) extra.push_back({"run.until_capture", "true"});
        if (cmd->count("--seed")) extra.push_back({"run.seed", std::to_string(a->seed)});
        if (!a->out.empty()) extra.push_back({"run.output_dir", a->out});
        if (a->mode == "distributed") extra.push_back({"run.mode", "RUN_MODE_DISTRIBUTED"});
        const auto scn = a->scenario.load(extra);
        if (scn.proto.run().mode() == scenario::RUN_MODE_DISTRIBUTED) {
          throw std::runtime_error("--mode distributed: the DDS services are not built yet; use --mode inproc");
        }
        const std::string out_dir = scn.proto.run().output_dir();
        std::filesystem::create_directories(out_dir);

        const mission::TargetModel model(scn);
        const mission::StopRule stop = mission::stop_rule(scn);
        ProgressBar bar;
        const auto result = mission::run_inproc(scn, model, stop, scn.proto.run().seed(),
                                                [&](uint64_t d, uint64_t t) { bar(d, t); });
        const auto summary = mission::summarise(result.records, result.summary_inputs);
        nlohmann::json j = mission::to_json(summary);
        j["scenario"] = scn.source_path;
        j["scenario_hash"] = scn.hash;
        j["mode"] = "inproc";
        j["seed"] = scn.proto.run().seed();
        mission::write_pulses_csv(result.records, out_dir + "/pulses.csv");
        if (!a->no_plots) mission::write_mission_plots(result.records, out_dir);
        mission::write_summary_json(j, out_dir + "/summary.json");
        std::cout << j.dump(2) << std::endl;
        return 0;
      });
    };
  });
}

}  // namespace despin::cli
