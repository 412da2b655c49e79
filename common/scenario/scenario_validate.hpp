// Validation of a parsed, defaulted scenario: every range, every file, every name.
#pragma once

#include "physics/beam.hpp"
#include "physics/units.hpp"
#include "physics/material.hpp"
#include "scenario/physical_bounds.hpp"
#include "scenario/scenario.pb.h"
#include "scenario/scenario_error.hpp"

namespace despin::scenario {

// Ranges enforced by validate_scenario (also quoted in docs/scenario-format.md).
namespace limits {
inline const Interval kWavelength_nm = closed(100.0, 20000.0);
inline const Interval kPulseEnergy_J = open_closed(0.0, 1000.0);
inline const Interval kPulseLength_ns = open_closed(0.0, 1e6);
inline const Interval kRepRate_hz = open_closed(0.0, 1e5);
inline const Interval kM2 = closed(1.0, 100.0);
inline const Interval kFocusDistance_m = open_closed(0.0, 1e6);
// The beam core's BeamConfig ranges ((0, 10] m waist, (0, 100] m aperture), in mm.
inline const Interval kWaistRadius_mm = open_closed(0.0, 1e4);
inline const Interval kApertureRadius_mm = open_closed(0.0, 1e5);
inline const Interval kRaysPerPulse = closed(100.0, 1e7);
inline const Interval kEfficiency = open_closed(0.0, 1.0);
inline const Interval kSuperGaussianOrder = closed(2.0, 100.0);
inline const Interval kMapResolution = closed(16.0, 1024.0);
inline const Interval kCandidates = closed(1.0, 64.0);
inline constexpr double kQuaternionNormTolerance = 1e-6;
}  // namespace limits

// What validation had to load anyway (so the loader does not load it twice).
struct ValidatedInputs {
  physics::MaterialLibrary materials;
  physics::TabulatedProfile profile_table;  // filled for PROFILE_TABULATED
};

// Checks `s` (already passed through fill_defaults) and adds every problem to `problems`.
// `inputs` is filled only as far as the checks succeed. Returns true when nothing was found.
bool validate_scenario(const Scenario& s, Problems& problems, ValidatedInputs& inputs);

}  // namespace despin::scenario
