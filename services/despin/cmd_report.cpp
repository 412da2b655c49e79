// despin report FILE.mcap [MORE.mcap...] --out DIR: summary.json, pulses.csv and plots rebuilt
// from a recording (a replayed or archived mission analysed later). Several files are one
// recording in order (run.mcap and run.2.mcap of a run whose recorder was restarted,
// docs/faults.md): a sample in more than one file counts once, a sample in none is the gap.
#include <google/protobuf/text_format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "cli_common.hpp"
#include "mcap/data_crc.hpp"
#include "mcap/reader.hpp"
#include "recorded_mission.hpp"
#include "scenario/scenario.pb.h"

namespace despin::cli {

namespace {
struct ReportArgs {
  std::vector<std::string> files;
  std::string out = "out/report";
  std::string target_id;
  std::string scenario_path;  // the run's scenario, when the recording lacks its announcement
  bool ignore_crc = false;    // forensics: read a recording whose data-section CRC mismatches
};
}  // namespace

void add_report_command(CLI::App& app, std::function<int()>& run) {
  auto a = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report", "rebuild summary.json, pulses.csv and plots from an MCAP recording");
  cmd->add_option("FILE", a->files, "recording (.mcap) of a distributed run; more files: one recording in order")
      ->required();
  cmd->add_option("--out", a->out, "output folder")->capture_default_str();
  cmd->add_option("--target-id", a->target_id, "target to report (default: the first recorded)");
  cmd->add_option("--scenario", a->scenario_path,
                  "scenario of the run (rate, efficiency, capture rate), instead of the recorded announcement");
  cmd->add_flag("--ignore-crc", a->ignore_crc,
                "read the recording even if its data-section CRC does not match (forensics; the figures may be wrong)");
  cmd->callback([a, &run] {
    run = [a] {
      return guarded("report", [&] {
        std::vector<mcap::Reader> readers;
        std::string name;  // "a.mcap" or "a.mcap + b.mcap"
        for (const std::string& f : a->files) {
          readers.push_back(mcap::Reader::open(f));
          if (!a->ignore_crc) mcap::require_data_crc(readers.back().bytes(), f);
          name += (name.empty() ? "" : " + ") + f;
        }
        std::vector<const mcap::Reader*> in_order;
        for (const auto& r : readers) in_order.push_back(&r);
        const ground::RecordedMission m = ground::mission_from_recording(in_order, a->target_id);
        scenario::Scenario scn;
        if (!a->scenario_path.empty()) {
          scn = scenario::load_scenario(a->scenario_path).proto;
        } else {
          if (m.scenario_text.empty()) {
            throw std::runtime_error(name + ": no ScenarioAnnouncement recorded for target '" + m.target_id +
                                     "': the repetition rate and efficiency are unknown; give the run's "
                                     "scenario with --scenario FILE");
          }
          // Only numbers are needed from the scenario: parse the announced (resolved) text
          // without re-validating files that an archive may no longer have.
          if (!google::protobuf::TextFormat::ParseFromString(m.scenario_text, &scn)) {
            throw std::runtime_error(name + ": the recorded ScenarioAnnouncement does not parse");
          }
        }
        mission::SummaryInputs in;
        in.rep_rate_hz = scn.laser().rep_rate_hz();
        in.efficiency_total = scn.laser().efficiency_total();
        in.capture_rate_rad_s = scn.run().capture_rate_deg_s() * M_PI / 180.0;
        if (!(in.rep_rate_hz > 0.0) || !(in.efficiency_total > 0.0)) {
          throw std::runtime_error(name + ": recorded scenario has no valid laser.rep_rate_hz / efficiency_total");
        }
        std::filesystem::create_directories(a->out);
        ground::write_recorded_report(m, in, a->out);
        std::printf("%s: %zu pulses of %s (%llu TwinState, %llu AimCommand, %llu PulseResult, %zu MissionForecast) -> %s/summary.json\n",
                    name.c_str(), m.records.size(), m.target_id.c_str(),
                    static_cast<unsigned long long>(m.twin_states), static_cast<unsigned long long>(m.aim_commands),
                    static_cast<unsigned long long>(m.pulse_results), m.forecasts.size(), a->out.c_str());
        if (m.truncated)
          std::fprintf(stderr, "despin report: %s has no end-of-run state (cut short): the report ends at seq %zu\n",
                       name.c_str(), m.records.size());
        if (readers.size() > 1)
          std::fprintf(stderr, "despin report: %zu files joined; %llu samples repeated (same topic and seq: in more than one file, or re-sent) counted once\n",
                       readers.size(), static_cast<unsigned long long>(m.repeats));
        if (m.deadline_misses > 0)
          std::fprintf(stderr, "despin report: %llu pulses were deadline misses (not applied by the twin)\n",
                       static_cast<unsigned long long>(m.deadline_misses));
        return 0;
      });
    };
  });
}

}  // namespace despin::cli
