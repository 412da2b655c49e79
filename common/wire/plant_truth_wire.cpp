#include "wire/plant_truth_wire.hpp"

#include "wire/shared_fields.hpp"

namespace despin::services {

despin::PlantTruth to_wire(const mission::TwinState& s, double k, const trace::PulseOutput* p, bool end_of_run,
                           const std::string& target_id) {
  despin::PlantTruth w;
  wire_detail::write_state_fields(w, s, target_id);
  w.coupling_scale(k);
  w.end_of_run(end_of_run);
  w.held(p == nullptr);
  if (p != nullptr) wire_detail::write_pulse_fields(w, *p);
  return w;
}

TruthSample from_wire(const despin::PlantTruth& w) {
  TruthSample t;
  t.state = wire_detail::read_state_fields(w);
  t.coupling_scale = w.coupling_scale();
  t.end_of_run = w.end_of_run();
  t.held = w.held();
  wire_detail::read_pulse_fields(w, t.pulse);
  return t;
}

}  // namespace despin::services
