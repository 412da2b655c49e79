#include "wire/recorded_samples.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstring>
#include <stdexcept>

#include "despinPubSubTypes.h"
#include "mcap/despin_schemas.hpp"

namespace despin::services {
namespace {

template <class T, class PubSub>
T decode(const mcap::Message& m, const std::string& topic) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(m.data.size()));
  std::memcpy(payload.data, m.data.data(), m.data.size());
  payload.length = static_cast<std::uint32_t>(m.data.size());
  PubSub type;
  T sample;
  if (!type.deserialize(&payload, &sample))
    throw std::runtime_error("recording: " + topic + " message " + std::to_string(m.sequence) + " does not decode as CDR");
  return sample;
}

std::string dds_topic(std::string_view type) { return mcap::despin_channel(type, 0).topic; }

template <class T, class PubSub>
bool dispatch(const mcap::Channel& c, const mcap::Message& m, const std::string& topic,
              const std::function<void(const T&)>& fn) {
  if (c.topic != topic) return false;
  if (fn) fn(decode<T, PubSub>(m, c.topic));
  return true;
}

}  // namespace

void for_each_recorded_sample(const mcap::Reader& rec, const RecordedSampleHandlers& on) {
  const std::string state = dds_topic("TwinState"), aim = dds_topic("AimCommand"), result = dds_topic("PulseResult"),
                    truth = dds_topic("PlantTruth"), scenario = dds_topic("ScenarioAnnouncement"),
                    forecast = dds_topic("MissionForecast");
  rec.for_each_message([&](const mcap::Channel& c, const mcap::Message& m) {
    if (c.message_encoding != "cdr") return;
    dispatch<despin::TwinState, despin::TwinStatePubSubType>(c, m, state, on.state) ||
        dispatch<despin::AimCommand, despin::AimCommandPubSubType>(c, m, aim, on.aim) ||
        dispatch<despin::PulseResult, despin::PulseResultPubSubType>(c, m, result, on.result) ||
        dispatch<despin::PlantTruth, despin::PlantTruthPubSubType>(c, m, truth, on.truth) ||
        dispatch<despin::ScenarioAnnouncement, despin::ScenarioAnnouncementPubSubType>(c, m, scenario, on.scenario) ||
        dispatch<despin::MissionForecast, despin::MissionForecastPubSubType>(c, m, forecast, on.forecast);
  });
}

}  // namespace despin::services
