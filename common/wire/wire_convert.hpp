// Conversions between the cores' plain structs and the IDL samples of the pulse cycle.
// Every physics value is a double copied as is: a value that crosses DDS keeps its bits, which
// is what makes the distributed run reproduce the in-process run exactly (docs/architecture.md).
#pragma once

#include <string>

#include "despin.h"
#include "mission/cores/twin_core.hpp"
#include "optimise/aim_optimiser.hpp"
#include "trace/ablation_tracer.hpp"

namespace despin::services {

// TwinState: seq, t_s, attitude, ω, L. The flags (end_of_run, ...) are the caller's.
despin::TwinState to_wire(const mission::TwinState& s, const std::string& target_id);
mission::TwinState from_wire(const despin::TwinState& s);

despin::PointingDisturbance to_wire(const trace::Disturbance& d, uint64_t seq, double t_s,
                                    const std::string& target_id);
trace::Disturbance from_wire(const despin::PointingDisturbance& d);

// AimCommand: what the tracer and the pulse record need of an AimDecision (hold fire, beam
// axis, aim point, merit); the optimiser's internal diagnostics stay in the optimiser.
despin::AimCommand to_wire(const optimise::AimDecision& a, double t_s, const std::string& target_id);
optimise::AimDecision from_wire(const despin::AimCommand& a);

// PulseResult of pulse seq; `result == nullptr` is a held pulse (zeros, held = true).
despin::PulseResult to_wire(const trace::PulseOutput* result, uint64_t seq, double t_s,
                            const std::string& target_id);
trace::PulseOutput from_wire(const despin::PulseResult& r);

}  // namespace despin::services
