// despin campaign SCENARIO --sweep PATH=FROM:TO:STEP [--samples N] --out DIR
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "mission/studies/campaign.hpp"

namespace despin::cli {

namespace {
struct CampaignArgs {
  ScenarioArgs scenario;
  std::vector<std::string> sweeps;
  int samples = 1;
  std::string out = "out/campaign";
};
}  // namespace

void add_campaign_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<CampaignArgs>();
  auto* cmd = app.add_subcommand(
      "campaign", "sweep scenario fields (Cartesian product) with Monte Carlo samples; CSV + PNG");
  a->scenario.add_to(*cmd);
  cmd->add_option("--sweep", a->sweeps,
                  "PATH[,PATH...]=FROM:TO:STEP, e.g. jitter.angle_1.sigma_urad,jitter.angle_2.sigma_urad=0:1000:100 "
                  "(repeatable; the first is the plot's x axis, the second its series)")
      ->required();
  cmd->add_option("--samples", a->samples, "Monte Carlo samples per point (seeds derived from run.seed)")
      ->check(CLI::Range(1, 10000))->capture_default_str();
  cmd->add_option("--out", a->out, "output folder: campaign.csv, campaign.png")->capture_default_str();
  cmd->callback([a, &run] {
    run = [a] {
      return guarded("campaign", [&] {
        mission::CampaignConfig cfg;
        cfg.scenario_path = a->scenario.path;
        for (const auto& s : a->scenario.sets) cfg.base_overrides.push_back(scenario::parse_override(s));
        for (const auto& s : a->sweeps) cfg.axes.push_back(mission::parse_sweep(s));
        cfg.samples = a->samples;
        const auto points = mission::run_campaign(cfg);
        std::filesystem::create_directories(a->out);
        mission::write_campaign_outputs(cfg, points, a->out);
        std::printf("%zu runs -> %s/campaign.csv, %s/campaign.png\n", points.size(), a->out.c_str(),
                    a->out.c_str());
        for (const auto& p : points) {
          std::printf("  ");
          for (double v : p.values) std::printf("%-10.6g ", v);
          std::printf("sample %d: dL_z/rev %.5g g m^2/s, transverse %.3g, held %llu\n", p.sample,
                      p.summary.delta_L_z_per_rev_kgm2_s * 1e3,
                      p.summary.transverse_delta_L_per_rev_kgm2_s * 1e3,
                      static_cast<unsigned long long>(p.summary.pulses_held));
        }
        return 0;
      });
    };
  });
}

}  // namespace despin::cli
