// CSV grid of relative fluence for a tabulated beam profile (laser.profile.table_path).
#pragma once

#include <string>

#include "physics/beam.hpp"
#include "scenario/scenario_error.hpp"

namespace despin::scenario {

// File format: one grid row per line (η from −half_extent to +half_extent, top line first is
// the most negative η), values separated by commas, each a finite number ≥ 0. Blank lines and
// lines starting with '#' are ignored. At least 2 × 2 values, every row the same length and
// a positive sum. Problems go to `problems` as "table.csv:line:col: ..." or "table.csv: ...".
// `out` is assigned only on success.
bool load_profile_table(const std::string& path, double half_extent,
                        physics::TabulatedProfile& out, Problems& problems);

}  // namespace despin::scenario
