// Units read from despin's field-name suffixes ("pulse_energy_J" → "J").
#pragma once

#include <string>

namespace despin::scenario {

// Unit of one field name, "" when the name carries none (dimensionless or a count).
std::string unit_of_field(const std::string& field_name);
// Unit of a dotted path: the last component that names a unit, so "target.spin.axis_B.x"
// has none and "geometry.laser_position_N_m.x" has "m". Index suffixes "[i]" are ignored.
std::string unit_of_path(const std::string& path);

}  // namespace despin::scenario
