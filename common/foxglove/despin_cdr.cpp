#include "foxglove/despin_cdr.hpp"

#include "foxglove/cdr_reader.hpp"

namespace despin::foxglove {

StateFields decode_state(Bytes b) {
  CdrReader r(b);
  StateFields s;
  s.seq = r.u64();
  s.t_s = r.f64();
  s.target_id = r.str();
  r.f64s(s.q_BN_wxyz);
  r.f64s(s.omega_BN_B_rad_s);
  return s;
}

AimFields decode_aim(Bytes b) {
  CdrReader r(b);
  AimFields a;
  a.seq = r.u64();
  a.t_s = r.f64();
  r.str();  // target_id
  a.hold_fire = r.boolean();
  r.f64s(a.aim_dir_N);
  r.f64s(a.aim_point_B_m);
  return a;
}

ResultFields decode_result(Bytes b) {
  CdrReader r(b);
  ResultFields p;
  p.seq = r.u64();
  p.t_s = r.f64();
  r.str();        // target_id
  r.skip_f64(12);  // delta_p_N, delta_p_B, delta_L_N, delta_L_B
  r.f64();        // energy_fired_J
  r.f64();        // energy_clipped_J
  p.energy_on_target_J = r.f64();
  r.f64();  // energy_restricted_J
  r.f64();  // energy_missed_J
  p.hits = r.i32();
  r.f64();  // peak_fluence_J_cm2
  r.f64();  // mean_cm_Ns_J
  p.held = r.boolean();
  return p;
}

ScenarioFields decode_scenario(Bytes b) {
  CdrReader r(b);
  ScenarioFields s;
  s.seq = r.u64();
  r.f64();  // t_s
  s.target_id = r.str();
  s.scenario_text = r.str();
  s.scenario_hash = r.u64();
  return s;
}

StatusFields decode_status(Bytes b) {
  CdrReader r(b);
  StatusFields s;
  r.u64();  // seq
  s.t_s = r.f64();
  s.service_name = r.str();
  r.str();  // target_id
  s.state = r.u32();
  for (int i = 0; i < 5; ++i) r.u64();  // last_seq, samples_in, samples_out, deadline_misses, liveliness_lost
  s.detail = r.str();
  return s;
}

RunControlFields decode_run_control(Bytes b) {
  CdrReader r(b);
  RunControlFields c;
  c.seq = r.u64();
  c.t_s = r.f64();
  c.target_id = r.str();
  c.command = r.u32();
  return c;
}

OperatorActionFields decode_operator_action(Bytes b) {
  CdrReader r(b);
  OperatorActionFields a;
  a.seq = r.u64();
  a.time_utc_ns = r.u64();
  r.str();  // target_id
  a.operator_name = r.str();
  a.command = r.u32();
  a.accepted = r.boolean();
  r.u64();  // run_control_seq
  a.reason = r.str();
  return a;
}

std::string service_state_name(std::uint32_t state) {
  static const char* const kNames[] = {"STARTING", "READY", "RUNNING", "PAUSED", "STOPPING", "FAILED"};
  return state < 6 ? kNames[state] : std::to_string(state);
}

std::string run_command_name(std::uint32_t command) {
  static const char* const kNames[] = {"START", "PAUSE", "RESUME", "STOP", "HOLD FIRE", "RELEASE FIRE"};
  return command < 6 ? kNames[command] : std::to_string(command);
}

}  // namespace despin::foxglove
