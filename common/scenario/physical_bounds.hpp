// Physical sanity bounds: limits that no other check implies, chosen so that every value a
// scenario may hold keeps the cores finite and a run's work bounded (docs/scenario-format.md,
// "Sanity bounds"). validate_scenario applies them; nothing else re-checks them.
#pragma once

#include <initializer_list>

#include "scenario/scenario.pb.h"
#include "scenario/scenario_error.hpp"

namespace despin::scenario {

namespace limits {
// Longest simulated time of a run (every stop condition, and run.max_duration_s).
inline constexpr double kMissionTime_s = 10.0 * 365.25 * 86400.0;  // 10 years
inline constexpr const char* kMissionTimeText = "the 10-year mission-time limit";
// The target turns at most a quarter revolution between pulses: slower pulsing aliases the
// rotation, and the attitude propagator's work per pulse grows with the angle.
inline constexpr double kMinPulsesPerSpinPeriod = 4.0;
// One revolution of the initial spin traces at most this many rays (rays_per_pulse × pulses
// per spin period): about a day of tracing at 1e7 rays/s.
inline constexpr double kMaxRaysPerRevolution = 1e12;
// The OU jitter processes step at most this many times per pulse interval.
inline constexpr double kMaxJitterStepsPerPulse = 1000.0;
inline const Interval kLaserDistance_m = open_closed(0.0, 1e5);   // 100 km
inline const Interval kJitterSigma_urad = closed(0.0, 1e5);       // 0.1 rad RMS
inline const Interval kPositionSigma_m = closed(0.0, 1e3);
inline const Interval kTimeScale = open_closed(0.0, 1e6);
// The optimiser's erosion radius and low-pass sigma, in jitter RMS: beyond 10 the kernel
// outgrows any map (and a huge multiple overflowed the pixel radius).
inline const Interval kJitterMultiple = closed(0.0, 10.0);
// RMS pointing error at the target the optimiser accepts (AimOptimiser's jitter_rms_rad
// range): beam jitter and both position errors seen from the laser distance.
inline constexpr double kMaxPointingRms_rad = 0.1;
}  // namespace limits

// Euclidean norm that neither overflows nor underflows (components scaled by the largest
// magnitude first); NaN if a component is NaN.
double scaled_norm(std::initializer_list<double> components);

// |ω| of the initial rate [rad/s] (0 at rest); NaN when it cannot be computed.
double initial_rate_rad_s(const Target& t);

// Adds a problem for each sanity bound `s` breaks: laser distance, jitter time step, pointing
// RMS, spin rate against the pulse rate and rays per revolution.
void check_physical_bounds(const Scenario& s, Problems& p);

}  // namespace despin::scenario
