// RotationMeasurement between its DDS form (idl/despin.idl) and mission::RotationMeasurement.
// Used by despin-twin (reads) and despin-plant (writes).
#pragma once

#include <string>

#include "despin.h"
#include "mission/cores/rotation_measurement.hpp"

namespace despin::services {

despin::RotationMeasurement to_wire(const mission::RotationMeasurement& m, const std::string& target_id);
mission::RotationMeasurement from_wire(const despin::RotationMeasurement& w);

}  // namespace despin::services
