#include "wire/wire_convert.hpp"

#include "wire/shared_fields.hpp"

namespace despin::services {

using wire_detail::arr;
using wire_detail::vec;

despin::TwinState to_wire(const mission::TwinState& s, const std::string& target_id) {
  despin::TwinState w;
  wire_detail::write_state_fields(w, s, target_id);
  w.coupling_scale(1.0);
  return w;
}

mission::TwinState from_wire(const despin::TwinState& w) { return wire_detail::read_state_fields(w); }

despin::PointingDisturbance to_wire(const trace::Disturbance& d, uint64_t seq, double t_s,
                                    const std::string& target_id) {
  despin::PointingDisturbance w;
  w.seq(seq);
  w.t_s(t_s);
  w.target_id(target_id);
  w.jitter_angle_1_rad(d.jitter_angle_1_rad);
  w.jitter_angle_2_rad(d.jitter_angle_2_rad);
  w.servicer_offset_N_m(arr(d.servicer_offset_N_m));
  w.target_offset_N_m(arr(d.target_offset_N_m));
  return w;
}

trace::Disturbance from_wire(const despin::PointingDisturbance& w) {
  trace::Disturbance d;
  d.jitter_angle_1_rad = w.jitter_angle_1_rad();
  d.jitter_angle_2_rad = w.jitter_angle_2_rad();
  d.servicer_offset_N_m = vec(w.servicer_offset_N_m());
  d.target_offset_N_m = vec(w.target_offset_N_m());
  return d;
}

despin::AimCommand to_wire(const optimise::AimDecision& a, double t_s, const std::string& target_id) {
  despin::AimCommand w;
  w.seq(a.seq);
  w.t_s(t_s);
  w.target_id(target_id);
  w.hold_fire(a.hold_fire);
  w.aim_dir_N(arr(a.aim_dir_N));
  w.aim_point_B_m(arr(a.aim_point_B_m));
  w.merit(a.merit);
  return w;
}

optimise::AimDecision from_wire(const despin::AimCommand& w) {
  optimise::AimDecision a;
  a.seq = w.seq();
  a.hold_fire = w.hold_fire();
  a.aim_dir_N = vec(w.aim_dir_N());
  a.aim_point_B_m = vec(w.aim_point_B_m());
  a.merit = w.merit();
  return a;
}

despin::PulseResult to_wire(const trace::PulseOutput* r, uint64_t seq, double t_s,
                            const std::string& target_id) {
  despin::PulseResult w;
  w.seq(seq);
  w.t_s(t_s);
  w.target_id(target_id);
  w.held(r == nullptr);
  if (r == nullptr) return w;  // IDL defaults: zeros
  wire_detail::write_pulse_fields(w, *r);
  w.delta_p_B_Ns(arr(r->delta_p_B_Ns));
  return w;
}

trace::PulseOutput from_wire(const despin::PulseResult& w) {
  trace::PulseOutput r;
  wire_detail::read_pulse_fields(w, r);
  r.delta_p_B_Ns = vec(w.delta_p_B_Ns());
  return r;
}

}  // namespace despin::services
