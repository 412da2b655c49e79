// despin-plant adapter: PlantCore over DDS (issue 7). The truth world fires every pulse the
// onboard chain fires (same AimCommand, same PointingDisturbance) on the TRUE state with the
// true coupling, and publishes what its sensors measure as RotationMeasurement.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "mission/core_configs.hpp"
#include "mission/firing_chain.hpp"
#include "mission/measurement_csv.hpp"
#include "mission/plant_core.hpp"
#include "mission/target_model.hpp"
#include "service_shell.hpp"

namespace despin::services {

struct PlantOptions {
  std::string feed_csv;  // also publish this measurement file (at its arrival times)
  bool no_sensors = false;  // publish only the file
  std::string report;    // at the end: JSON comparing the twin's last state with the truth
};

class PlantService {
  dds::Reader<despin::AimCommand> aim_in_;
  dds::Reader<despin::PointingDisturbance> disturbance_in_;
  dds::Reader<despin::TwinState> twin_in_;  // only to report the twin's error against the truth
  dds::Writer<despin::RotationMeasurement> measurement_out_;

 public:
  PlantService(dds::Participant& participant, ServiceShell& shell, const scenario::LoadedScenario& scn,
               PlantOptions options);
  int run();

 private:
  void take_inputs();
  void advance();   // fires every pulse whose aim and disturbance are here, in seq order
  void measure();   // samples the sensors at the current pulse instant and publishes what is due
  void write_report() const;

  ServiceShell& shell_;
  PlantOptions options_;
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
};

}  // namespace despin::services
