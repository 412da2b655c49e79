// despin-plant adapter: PlantCore over DDS (docs/resync.md). The truth world fires every pulse the
// onboard chain fires (same AimCommand, same PointingDisturbance) on the TRUE state with the
// true coupling, and publishes what its sensors measure as RotationMeasurement.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "mission/cores/core_configs.hpp"
#include "mission/cores/firing_chain.hpp"
#include "mission/estimation/measurement_csv.hpp"
#include "mission/cores/plant_core.hpp"
#include "mission/cores/target_model.hpp"
#include "closed_loop_command.hpp"
#include "kit/service_shell.hpp"
#include "kit/state_journal.hpp"

namespace despin::services {

struct PlantOptions {
  std::string feed_csv;  // also publish this measurement file (at its arrival times)
  bool no_sensors = false;  // publish only the file
  std::string report;    // at the end: JSON comparing the twin's last state with the truth
  std::string journal;   // durable state: every fired pulse, replayed by a restarted plant (docs/faults.md)
  ClosedLoopOptions closed_loop;              // `despin-plant closed-loop ...`
  CLI::App* closed_loop_command = nullptr;    // set by add_flags
};

class PlantService {
  dds::Reader<despin::AimCommand> aim_in_;
  dds::Reader<despin::PointingDisturbance> disturbance_in_;
  dds::Reader<despin::TwinState> twin_in_;  // only to report the twin's error against the truth
  dds::Writer<despin::RotationMeasurement> measurement_out_;  // what the sensors measure -> twin
  dds::Writer<despin::PlantTruth> truth_out_;  // the truth of each pulse -> supervisor, recorder

 public:
  static constexpr const char* kName = "despin-plant";
  static const char* const kHelp;  // --help text: what the process does
  using Options = PlantOptions;
  static void add_flags(CLI::App& app, Options& options);
  // `closed-loop`: the whole closed loop in one process, no DDS (closed_loop_command.hpp).
  static std::optional<int> run_subcommand(const Options& options);

  PlantService(dds::Participant& participant, ServiceShell& shell, const scenario::LoadedScenario& scn,
               PlantOptions options);
  int run();

 private:
  void take_inputs();
  void advance();   // fires every pulse whose aim and disturbance are here, in seq order
  // Samples the sensors at the current pulse instant and publishes what is due, then the
  // delivery marker of the instant (docs/faults.md: a lockstep twin waits for it); `replay`:
  // only keeps it as the last delivery.
  void measure(bool replay = false);
  void publish_last_delivery();  // again: for a reader that matched late (a restarted twin)
  void resume_from_journal();    // --journal of this run: step through what the dead plant fired
  void write_report() const;
  void publish_end_truth();  // the true state after the last pulse, once the twin's run ended

  ServiceShell& shell_;
  PlantOptions options_;
  std::string scenario_hash_;  // the journal's run
  mission::TargetModel model_;
  mission::PlantCore plant_;
  mission::FiringChain firing_;
  std::vector<mission::TimedMeasurement> file_;
  size_t next_file_ = 0;
  ServiceCounters counters_;
  std::map<uint64_t, despin::AimCommand> aims_;
  std::map<uint64_t, despin::PointingDisturbance> disturbances_;
  std::map<uint64_t, mission::TwinState> truth_;  // truth before pulse seq (for the report)
  despin::TwinState last_twin_;
  bool have_twin_ = false;
  uint64_t published_ = 0;
  bool end_truth_published_ = false;
  std::optional<StateJournal> journal_;
  std::vector<despin::RotationMeasurement> last_delivery_;  // with its marker last
  std::optional<despin::PlantTruth> last_truth_;
  int last_measurement_readers_ = 0;
};

}  // namespace despin::services
