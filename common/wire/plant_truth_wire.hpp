// PlantTruth between its DDS form (idl/despin.idl) and the cores' structs: the true state just
// before pulse seq and the pulse as fired on it. Written by despin-plant, read by the
// supervisor (closed-loop records and resync rows).
#pragma once

#include <string>

#include "despin.h"
#include "mission/cores/twin_core.hpp"
#include "trace/ablation_tracer.hpp"

namespace despin::services {

struct TruthSample {
  mission::TwinState state;       // true state just before pulse state.seq
  double coupling_scale = 1.0;    // the true k
  bool end_of_run = false;        // no pulse follows
  bool held = true;               // pulse not fired on the truth
  trace::PulseOutput pulse;       // as fired on the truth, × k (zeros when held)
};

// `pulse` nullptr: held (or the end state).
despin::PlantTruth to_wire(const mission::TwinState& truth, double coupling_scale, const trace::PulseOutput* pulse,
                           bool end_of_run, const std::string& target_id);
TruthSample from_wire(const despin::PlantTruth& w);

}  // namespace despin::services
