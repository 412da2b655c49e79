#include "operator_commands.hpp"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace despin::console {
namespace {
constexpr std::string_view kNames[] = {"START", "PAUSE", "RESUME", "STOP", "HOLD_FIRE", "RELEASE_FIRE"};
constexpr const char* kAllowed = "PAUSE, RESUME, STOP, HOLD_FIRE, RELEASE_FIRE";

bool name_char(char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == ' ' || c == '.' ||
         c == '_' || c == '@' || c == '-';
}
}  // namespace

void check_operator_name(const std::string& who) {
  if (who.empty() || who.size() > 64) throw std::invalid_argument("field \"operator\": 1..64 characters, got " + std::to_string(who.size()));
  for (char ch : who)
    if (!name_char(ch)) throw std::invalid_argument("field \"operator\": only A-Z a-z 0-9 space . _ @ - are allowed");
}

AcknowledgeRequest parse_acknowledge_request(std::string_view body) {
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::invalid_argument("the body is not a JSON object");
  if (!j.contains("alarm_id") || !j["alarm_id"].is_string() || j["alarm_id"].get<std::string>().empty() ||
      j["alarm_id"].get<std::string>().size() > 256)
    throw std::invalid_argument("field \"alarm_id\": a string of 1..256 characters, the alarm's id (\"service_silent/despin-tracer\")");
  if (!j.contains("operator") || !j["operator"].is_string())
    throw std::invalid_argument("field \"operator\": a string, who acknowledges (1..64 of A-Z a-z 0-9 space . _ @ -)");
  const std::string who = j["operator"].get<std::string>();
  check_operator_name(who);
  for (const auto& [k, v] : j.items())
    if (k != "alarm_id" && k != "operator") throw std::invalid_argument("unknown field \"" + k + "\" (allowed: alarm_id, operator)");
  return {j["alarm_id"].get<std::string>(), who};
}

std::optional<RunCommandValue> operator_command_named(std::string_view name) {
  for (std::uint32_t i = 1; i < std::size(kNames); ++i)  // START is the supervisor's alone
    if (kNames[i] == name) return static_cast<RunCommandValue>(i);
  return std::nullopt;
}

std::string command_name(RunCommandValue c) {
  const auto i = static_cast<std::uint32_t>(c);
  return i < std::size(kNames) ? std::string(kNames[i]) : "command " + std::to_string(i);
}

CommandRequest parse_command_request(std::string_view body) {
  const nlohmann::json j = nlohmann::json::parse(body, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::invalid_argument("the body is not a JSON object");
  if (!j.contains("command") || !j["command"].is_string())
    throw std::invalid_argument(std::string("field \"command\": a string, one of ") + kAllowed);
  const auto c = operator_command_named(j["command"].get<std::string>());
  if (!c) throw std::invalid_argument("field \"command\": \"" + j["command"].get<std::string>() + "\" is not one of " + kAllowed);
  if (!j.contains("operator") || !j["operator"].is_string())
    throw std::invalid_argument("field \"operator\": a string, who gives the command (1..64 of A-Z a-z 0-9 space . _ @ -)");
  const std::string who = j["operator"].get<std::string>();
  check_operator_name(who);
  for (const auto& [k, v] : j.items())
    if (k != "command" && k != "operator") throw std::invalid_argument("unknown field \"" + k + "\" (allowed: command, operator)");
  return {*c, who};
}

void RunView::apply(RunCommandValue c, bool fire_held_after, bool from_supervisor) {
  if (c == RunCommandValue::Start && from_supervisor) *this = RunView{target_id};  // a new run
  if (fire_held_after) fire_held = true;
  switch (c) {
    case RunCommandValue::Start: started = true; paused = false; break;
    case RunCommandValue::Pause: started = true; paused = true; break;
    case RunCommandValue::Resume: started = true; paused = false; break;
    case RunCommandValue::Stop: stopped = true; break;
    case RunCommandValue::HoldFire: fire_held = true; break;
    case RunCommandValue::ReleaseFire: fire_held = false; break;
  }
}

std::string refusal(const RunView& run, RunCommandValue c) {
  if (run.target_id.empty() || !run.started) return "no run is going on (no RunControl START seen on the domain)";
  if (run.stopped) return "the run has stopped";
  switch (c) {
    case RunCommandValue::Pause: return run.paused ? "the run is paused already" : "";
    case RunCommandValue::Resume: return run.paused ? "" : "the run is not paused";
    case RunCommandValue::Stop: return "";
    case RunCommandValue::HoldFire: return run.fire_held ? "fire is held already" : "";
    case RunCommandValue::ReleaseFire: return run.fire_held ? "" : "fire is not held";
    case RunCommandValue::Start: return "START is the supervisor's (despin run)";
  }
  return "unknown command";
}

std::string run_status_json(const RunView& run, const LiveView& live) {
  static constexpr const char* kStates[] = {"STARTING", "READY", "RUNNING", "PAUSED", "STOPPING", "FAILED"};
  const char* state = run.target_id.empty() || !run.started ? "none"
                      : run.stopped                         ? "stopped"
                      : run.paused                          ? "paused"
                                                            : "running";
  nlohmann::json j{{"state", state}, {"target_id", run.target_id}, {"fire_held", run.fire_held}, {"twin", nullptr},
                   {"services", nlohmann::json::object()}};
  if (const auto& t = live.twin)
    j["twin"] = {{"seq", t->seq}, {"t_s", t->t_s}, {"pulses_applied", t->pulses_applied}, {"hold", t->hold},
                 {"end_of_run", t->end_of_run}};
  for (const ServiceView& s : live.services)
    j["services"][s.name] = {{"state", s.state < std::size(kStates) ? kStates[s.state] : "state " + std::to_string(s.state)},
                             {"last_seq", s.last_seq}};
  return j.dump();
}

}  // namespace despin::console
