// The material library file (deploy/materials.pbtxt, schema materials.proto) → physics.
#pragma once

#include <string>
#include <vector>

#include "physics/material.hpp"
#include "scenario/materials.pb.h"
#include "scenario/scenario_error.hpp"

namespace despin::scenario {

// Loads, validates and converts a material library file. Throws ScenarioError listing every
// problem (syntax with file:line:col, values as "file: material[name].field = value unit:
// allowed range ...").
physics::MaterialLibrary load_material_library(const std::string& path);

// Same, adding problems to `problems` (whose file is the library path) instead of throwing.
// `out` is assigned only when the library has no problem. Returns true on success.
bool load_material_library(const std::string& path, Problems& problems,
                           physics::MaterialLibrary& out);

// Validates a parsed library and converts it; `out` is assigned only on success.
bool build_material_library(const MaterialLibrary& proto, Problems& problems,
                            physics::MaterialLibrary& out);

// Numeric fields set in `entry` (dotted paths relative to the coupling message, e.g.
// "threshold_J_cm2", "peak.cm_Ns_J", "point", "density_kg_m3") that have no provenance record
// with that `field`. Used to keep every number in the library sourced.
std::vector<std::string> fields_without_provenance(const MaterialEntry& entry);

}  // namespace despin::scenario
