// The operator's commands at the console (docs/console.md, "Commands"), without DDS: the
// request body, what the console knows of the run from the RunControl samples it sees, and
// whether the run's state allows a command (else the reason, answered 409 and recorded).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace despin::console {

// idl/despin.idl RunCommand, by value (run_commands.cpp checks them against the idlc enum).
enum class RunCommandValue : std::uint32_t { Start = 0, Pause = 1, Resume = 2, Stop = 3, HoldFire = 4, ReleaseFire = 5 };

// "PAUSE", "RESUME", "STOP", "HOLD_FIRE", "RELEASE_FIRE" (what an operator may send), or nullopt.
std::optional<RunCommandValue> operator_command_named(std::string_view name);
std::string command_name(RunCommandValue c);  // "START", ..., "RELEASE_FIRE"

struct CommandRequest {
  RunCommandValue command = RunCommandValue::Pause;
  std::string operator_name;  // 1..64 of [A-Za-z0-9 ._@-]
};
// The body of POST /api/command: {"command": "PAUSE", "operator": "alice"}. Throws
// std::invalid_argument with the field and what is allowed.
CommandRequest parse_command_request(std::string_view body);

// Throws std::invalid_argument unless `who` is 1..64 of [A-Za-z0-9 ._@-].
void check_operator_name(const std::string& who);

// The body of POST /api/alarm/acknowledge: {"alarm_id": "service_silent/despin-tracer",
// "operator": "alice"}. Throws std::invalid_argument with the field and what is allowed.
struct AcknowledgeRequest {
  std::string alarm_id;
  std::string operator_name;
};
AcknowledgeRequest parse_acknowledge_request(std::string_view body);

// The run as the console sees it on RunControl (the supervisor's and its own commands).
struct RunView {
  std::string target_id;  // the run's target ("": no run seen)
  bool started = false, paused = false, stopped = false, fire_held = false;
  // One RunControl sample; `from_supervisor`: its writer is the supervisor (a START of its
  // begins a new run: stop and hold forgotten).
  void apply(RunCommandValue c, bool fire_held_after, bool from_supervisor);
};

// "" when the run's state allows `c`, else the reason ("the run is paused already").
std::string refusal(const RunView& run, RunCommandValue c);

// What the console last took of the run's own samples (alarm_watch.hpp): the twin's last
// TwinState and each service's last heartbeat.
struct TwinView {
  std::uint64_t seq = 0, pulses_applied = 0;
  double t_s = 0.0;
  bool hold = false, end_of_run = false;
};
struct ServiceView {
  std::string name;
  std::uint32_t state = 0;  // idl/despin.idl ServiceState by value: 0 STARTING .. 5 FAILED
  std::uint64_t last_seq = 0;
};
struct LiveView {
  std::optional<TwinView> twin;
  std::vector<ServiceView> services;  // by name
};

// The body of GET /api/run, for scripts and monitors that ask where the run is without a
// WebSocket: {"state": "none" | "running" | "paused" | "stopped", "target_id", "fire_held",
// "twin": {"seq", "t_s", "pulses_applied", "hold", "end_of_run"} or null before a TwinState,
// "services": {"despin-twin": {"state": "PAUSED", "last_seq"}, ...}}.
std::string run_status_json(const RunView& run, const LiveView& live);

}  // namespace despin::console
