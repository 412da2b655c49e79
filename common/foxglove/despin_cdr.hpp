// The fields of despin's samples that the derived Foxglove channels use, decoded from their
// raw XCDR1 bytes (idl/despin.idl field order; cdr_reader.hpp). Every decoder reads the
// fields in the IDL's order up to the last one it needs and throws std::runtime_error when
// the bytes end early.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace despin::foxglove {

using Bytes = std::span<const std::uint8_t>;

struct StateFields {  // despin::TwinState
  std::uint64_t seq = 0;
  double t_s = 0;
  std::string target_id;
  double q_BN_wxyz[4] = {1, 0, 0, 0};
  double omega_BN_B_rad_s[3] = {0, 0, 0};
};

struct AimFields {  // despin::AimCommand
  std::uint64_t seq = 0;
  double t_s = 0;
  bool hold_fire = false;
  double aim_dir_N[3] = {0, 0, 0};
  double aim_point_B_m[3] = {0, 0, 0};
};

struct ResultFields {  // despin::PulseResult
  std::uint64_t seq = 0;
  double t_s = 0;
  double energy_on_target_J = 0;
  std::int32_t hits = 0;
  bool held = false;
};

struct ScenarioFields {  // despin::ScenarioAnnouncement
  std::uint64_t seq = 0;
  std::string target_id;
  std::string scenario_text;
  std::uint64_t scenario_hash = 0;
};

struct StatusFields {  // despin::ServiceStatus
  double t_s = 0;
  std::string service_name;
  std::uint32_t state = 0;  // despin::ServiceState
  std::string detail;
};

struct RunControlFields {  // despin::RunControl
  std::uint64_t seq = 0;
  double t_s = 0;
  std::string target_id;
  std::uint32_t command = 0;  // despin::RunCommand
};

struct OperatorActionFields {  // despin::OperatorAction
  std::uint64_t seq = 0;
  std::uint64_t time_utc_ns = 0;
  std::string operator_name;
  std::uint32_t command = 0;
  bool accepted = false;
  std::string reason;
};

StateFields decode_state(Bytes b);
AimFields decode_aim(Bytes b);
ResultFields decode_result(Bytes b);
ScenarioFields decode_scenario(Bytes b);
StatusFields decode_status(Bytes b);
RunControlFields decode_run_control(Bytes b);
OperatorActionFields decode_operator_action(Bytes b);

// "SERVICE_RUNNING" -> "RUNNING"; "RUN_HOLD_FIRE" -> "HOLD FIRE" (an unknown value: its number).
std::string service_state_name(std::uint32_t state);
std::string run_command_name(std::uint32_t command);

}  // namespace despin::foxglove
