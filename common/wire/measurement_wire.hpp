// RotationMeasurement between its DDS form (idl/despin.idl) and mission::RotationMeasurement.
// Used by despin-twin (reads) and despin-plant (writes).
#pragma once

#include <string>

#include "despin.h"
#include "mission/cores/rotation_measurement.hpp"

namespace despin::services {

despin::RotationMeasurement to_wire(const mission::RotationMeasurement& m, const std::string& target_id);
mission::RotationMeasurement from_wire(const despin::RotationMeasurement& w);

// despin-plant's delivery marker (docs/faults.md): a RotationMeasurement that measures nothing,
// source kDeliveryMarkerSource, seq = the pulse whose instant's deliveries it follows, t_s
// its time. Published after every delivery (one writer: reliable, in order), so a lockstep
// twin knows that every measurement of pulse seq's instant is here and applies them exactly
// where the in-process loop does.
inline constexpr const char* kDeliveryMarkerSource = "plant:delivered";
despin::RotationMeasurement delivery_marker(uint64_t seq, double t_s, const std::string& target_id);
bool is_delivery_marker(const despin::RotationMeasurement& w);

}  // namespace despin::services
