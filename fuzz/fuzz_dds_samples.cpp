// Fuzzes the decoding of every DDS sample type a despin service can receive: the Fast DDS
// types generated from idl/despin.idl, deserialised by the type support every despin topic
// is created with (dds::SafeType, common/dds/safe_type.hpp) exactly as a DataReader does on
// take(). The first byte picks the type, the rest is the payload (encapsulation header and
// CDR). Decoding may fail (false) but must never crash, throw past deserialize() or
// allocate what the payload does not hold.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "dds/safe_type.hpp"

namespace {

template <class Generated>
void decode(const uint8_t* data, size_t size) {
  despin::dds::SafeType<Generated> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<uint32_t>(size);
  typename Generated::type sample;
  (void)type.deserialize(&payload, &sample);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > (1u << 20)) return 0;
  const uint8_t which = data[0] % 13;  // one of the 13 topic types of the topology
  ++data;
  --size;
  switch (which) {
    case 0: decode<despin::TwinStatePubSubType>(data, size); break;
    case 1: decode<despin::PointingDisturbancePubSubType>(data, size); break;
    case 2: decode<despin::AimCommandPubSubType>(data, size); break;
    case 3: decode<despin::PulseResultPubSubType>(data, size); break;
    case 4: decode<despin::MeritMapPubSubType>(data, size); break;
    case 5: decode<despin::RotationMeasurementPubSubType>(data, size); break;
    case 6: decode<despin::ServiceStatusPubSubType>(data, size); break;
    case 7: decode<despin::ScenarioAnnouncementPubSubType>(data, size); break;
    case 8: decode<despin::RunControlPubSubType>(data, size); break;
    case 9: decode<despin::PlantTruthPubSubType>(data, size); break;
    case 10: decode<despin::OperatorActionPubSubType>(data, size); break;
    case 11: decode<despin::MissionForecastPubSubType>(data, size); break;
    default: decode<despin::AlarmPubSubType>(data, size); break;
  }
  return 0;
}
