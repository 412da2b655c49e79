// The operator's alarms without DDS (docs/console.md, "Alarms"): the scenario's alarm limits
// (scenario.proto AlarmLimits) turned into alarm states from what the console sees on the
// domain: each TwinState (mission time, ω_B) and each service's heartbeat (state, deadline
// misses, samples dropped, when it arrived). evaluate() applies every rule and returns the
// alarms whose state changed, each to be published as one despin_Alarm sample;
// acknowledge() is the operator's acknowledgement. alarm_watch.hpp puts it on DDS.
//
// Rules (one alarm instance per rule and subject, id "<rule>/<subject>"):
//   transverse_rate/omega_transverse  WARNING   |ω_B off the run's initial spin axis| > limit (0 = off)
//   omega_rising/omega_magnitude      WARNING   |ω|(t) − |ω|(t − 2π/|ω(t)|) > limit (one revolution back)
//   deadline_misses/<service>         WARNING   the service's deadline_misses > limit
//   recorder_drops/despin-recorder    WARNING   the recorder's samples_dropped > limit
//   service_failed/<service>          CRITICAL  its last heartbeat says FAILED
//   service_silent/<service>          CRITICAL  no heartbeat for > silent_heartbeats × 0.25 s,
//                                               its last one not STOPPING (nor FAILED)
// Lifecycle of an occurrence: RAISED (condition true) → ACKNOWLEDGED (by an operator) and
// CLEARED (condition false again) in either order; a cleared alarm that returns is a new
// occurrence (RAISED, acknowledgement reset).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace despin::console::alarms {

enum class Level : std::uint32_t { Watch = 0, Warning = 1, Critical = 2 };     // = despin_AlarmLevel
enum class State : std::uint32_t { Raised = 0, Acknowledged = 1, Cleared = 2 };  // = despin_AlarmState
// despin_ServiceState values the rules look at.
inline constexpr std::uint32_t kServiceStopping = 4, kServiceFailed = 5;
// Every service beats at 4 Hz (services/kit/service_shell.cpp).
inline constexpr double kHeartbeatPeriod_s = 0.25;
inline constexpr const char* kRecorderName = "despin-recorder";

// scenario.proto AlarmLimits; the defaults are the scenario's (common/scenario/scenario_defaults.hpp).
struct Limits {
  double transverse_rate_deg_s;
  std::uint64_t deadline_misses;
  double silent_heartbeats;
  std::uint64_t recorder_drops;
  double omega_rising_deg_s;
};
Limits default_limits();
// The limits of an announced scenario (its protobuf text, defaults filled in by the
// supervisor); a field absent keeps its default. Throws std::invalid_argument naming the
// parse problem.
Limits limits_from_scenario_text(const std::string& scenario_text);

struct Alarm {
  std::string id, rule, subject, unit, detail;
  Level level = Level::Watch;
  State state = State::Raised;
  double value = 0.0, limit = 0.0;
  double t_s = 0.0;  // mission time of the newest TwinState at this change
  std::uint64_t raised_utc_ns = 0, acknowledged_utc_ns = 0, cleared_utc_ns = 0;
  std::string acknowledged_by;
};

struct ServiceBeat {
  std::string name;
  std::uint32_t state = 0;  // despin_ServiceState
  std::uint64_t deadline_misses = 0;
  std::uint64_t samples_dropped = 0;
  std::string detail;
};

class AlarmRules {
 public:
  explicit AlarmRules(Limits limits = default_limits());
  // A new run (a new scenario announced): new limits, the run's spin axis, revolution
  // history and heartbeats forgotten. Alarms stay; the next evaluate() clears those whose
  // condition is gone.
  void new_run(Limits limits);
  // The first run announced to this console: its limits; what was heard stays (its services'
  // heartbeats can come before the announcement: a supervisor's endpoints may be discovered
  // after its services' are).
  void set_limits(Limits limits) { limits_ = limits; }
  const Limits& limits() const { return limits_; }

  void on_twin_state(std::uint64_t seq, double t_s, const std::array<double, 3>& omega_B_rad_s);
  void on_status(const ServiceBeat& beat, std::uint64_t now_utc_ns);
  // The watcher's own loop did not run for a while (starved or frozen): heartbeats queued
  // meanwhile may not have been taken yet, so silence is judged from now on, not from before.
  void own_loop_stalled(std::uint64_t now_utc_ns);
  // Applies every rule at now; the alarms whose state changed, in id order.
  std::vector<Alarm> evaluate(std::uint64_t now_utc_ns);
  // The acknowledged alarm (to publish), or why it cannot be acknowledged.
  std::variant<Alarm, std::string> acknowledge(const std::string& id, const std::string& operator_name,
                                               std::uint64_t now_utc_ns);
  std::vector<Alarm> alarms() const;  // every alarm seen, in id order

  // The quantities the omega rules compare (for tests and the detail text).
  std::optional<double> transverse_rate_deg_s() const { return transverse_deg_s_; }
  std::optional<double> omega_rise_over_revolution_deg_s() const { return rise_deg_s_; }

 private:
  struct Condition {
    std::string rule, subject, unit, detail;
    Level level;
    double value, limit;
  };
  struct Heard {
    ServiceBeat beat;
    std::uint64_t at_utc_ns;
  };
  std::map<std::string, Condition> conditions(std::uint64_t now_utc_ns) const;

  Limits limits_;
  std::map<std::string, Alarm> alarms_;
  std::map<std::string, Heard> heard_;
  std::optional<std::array<double, 3>> spin_axis_B_;
  std::deque<std::pair<double, double>> omega_history_;  // (t_s, |ω| [deg/s]) of recent states
  std::optional<std::uint64_t> last_seq_;
  std::optional<double> transverse_deg_s_, rise_deg_s_;
  double t_s_ = 0.0;
};

const char* level_name(Level level);  // "WATCH", "WARNING", "CRITICAL"
const char* state_name(State state);  // "RAISED", "ACKNOWLEDGED", "CLEARED"

}  // namespace despin::console::alarms
