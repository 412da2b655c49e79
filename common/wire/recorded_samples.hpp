// The pulse-cycle samples of a recording (docs/mcap.md) decoded back from their CDR, in file
// order: the one reader of recorded samples for `despin report` (a recording into pulses.csv)
// and for the supervisor, which takes from the recording what its own readers missed
// (docs/faults.md, "supervisor frozen"). Only the generated Fast DDS types: no DDS entities.
#pragma once

#include <functional>
#include <string>

#include "despin.h"
#include "mcap/reader.hpp"

namespace despin::services {

// A handler left empty skips its topic (nothing is decoded for it).
struct RecordedSampleHandlers {
  std::function<void(const despin::TwinState&)> state;
  std::function<void(const despin::AimCommand&)> aim;
  std::function<void(const despin::PulseResult&)> result;
  std::function<void(const despin::PlantTruth&)> truth;
  std::function<void(const despin::ScenarioAnnouncement&)> scenario;
  std::function<void(const despin::MissionForecast&)> forecast;
};

// Calls the handler of each message of the six topics, in file order. Throws
// std::runtime_error naming the topic and message sequence when a payload does not decode.
void for_each_recorded_sample(const mcap::Reader& recording, const RecordedSampleHandlers& on);

}  // namespace despin::services
