#include "wire/plant_truth_wire.hpp"

#include "wire/pulse_fields.hpp"

namespace despin::services {

using wire_detail::arr;
using wire_detail::vec;

despin::PlantTruth to_wire(const mission::TwinState& s, double k, const trace::PulseOutput* p, bool end_of_run,
                           const std::string& target_id) {
  despin::PlantTruth w;
  w.seq(s.seq);
  w.t_s(s.t_s);
  w.target_id(target_id);
  w.q_BN_wxyz({s.q_BN.w(), s.q_BN.x(), s.q_BN.y(), s.q_BN.z()});
  w.omega_BN_B_rad_s(arr(s.omega_BN_B_rad_s));
  w.L_N_kgm2_s(arr(s.L_N_kgm2_s));
  w.coupling_scale(k);
  w.end_of_run(end_of_run);
  w.held(p == nullptr);
  if (p != nullptr) wire_detail::write_pulse_fields(w, *p);
  return w;
}

TruthSample from_wire(const despin::PlantTruth& w) {
  TruthSample t;
  t.state.seq = w.seq();
  t.state.t_s = w.t_s();
  const auto& q = w.q_BN_wxyz();
  t.state.q_BN = Quat(q[0], q[1], q[2], q[3]);
  t.state.omega_BN_B_rad_s = vec(w.omega_BN_B_rad_s());
  t.state.L_N_kgm2_s = vec(w.L_N_kgm2_s());
  t.coupling_scale = w.coupling_scale();
  t.end_of_run = w.end_of_run();
  t.held = w.held();
  wire_detail::read_pulse_fields(w, t.pulse);
  return t;
}

}  // namespace despin::services
