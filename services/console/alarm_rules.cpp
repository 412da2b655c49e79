#include "alarm_rules.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "scenario/scenario.pb.h"
#include "scenario/scenario_defaults.hpp"

namespace despin::console::alarms {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;
constexpr std::size_t kMaxOmegaHistory = 1u << 21;  // states kept for the revolution look-back

std::string number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

class ParseErrors : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int line, int column, const std::string& message) override {
    if (first.empty()) first = "line " + std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " + message;
  }
  std::string first;
};

}  // namespace

Limits default_limits() {
  namespace d = scenario::defaults;
  return {d::kAlarmTransverseRate_deg_s, d::kAlarmDeadlineMisses, d::kAlarmSilentHeartbeats, d::kAlarmRecorderDrops,
          d::kAlarmOmegaRising_deg_s};
}

Limits limits_from_scenario_text(const std::string& text) {
  scenario::Scenario s;
  google::protobuf::TextFormat::Parser parser;
  ParseErrors errors;
  parser.RecordErrorsTo(&errors);
  parser.AllowUnknownField(true);  // a scenario of a newer despin: its alarm limits still count
  if (!parser.ParseFromString(text, &s)) throw std::invalid_argument("announced scenario: " + errors.first);
  Limits l = default_limits();
  const auto& a = s.alarms();
  if (a.has_transverse_rate_deg_s()) l.transverse_rate_deg_s = a.transverse_rate_deg_s();
  if (a.has_deadline_misses()) l.deadline_misses = a.deadline_misses();
  if (a.has_silent_heartbeats()) l.silent_heartbeats = a.silent_heartbeats();
  if (a.has_recorder_drops()) l.recorder_drops = a.recorder_drops();
  if (a.has_omega_rising_deg_s()) l.omega_rising_deg_s = a.omega_rising_deg_s();
  return l;
}

AlarmRules::AlarmRules(Limits limits) : limits_(limits) {}

void AlarmRules::new_run(Limits limits) {
  limits_ = limits;
  heard_.clear();
  spin_axis_B_.reset();
  omega_history_.clear();
  last_seq_.reset();
  transverse_deg_s_.reset();
  rise_deg_s_.reset();
}

void AlarmRules::on_twin_state(std::uint64_t seq, double t_s, const std::array<double, 3>& w) {
  if (last_seq_ && seq < *last_seq_) {  // the twin started again: a new run's states
    spin_axis_B_.reset();
    omega_history_.clear();
  }
  if (last_seq_ && seq == *last_seq_) return;  // a republished state
  last_seq_ = seq;
  t_s_ = t_s;
  const double norm = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  if (!std::isfinite(norm)) return;
  if (!spin_axis_B_ && norm > 0.0) spin_axis_B_ = std::array<double, 3>{w[0] / norm, w[1] / norm, w[2] / norm};
  if (spin_axis_B_) {
    const auto& a = *spin_axis_B_;
    const double along = w[0] * a[0] + w[1] * a[1] + w[2] * a[2];
    const double tx = w[0] - along * a[0], ty = w[1] - along * a[1], tz = w[2] - along * a[2];
    transverse_deg_s_ = std::sqrt(tx * tx + ty * ty + tz * tz) * kDegPerRad;
  }
  const double w_deg_s = norm * kDegPerRad;
  omega_history_.emplace_back(t_s, w_deg_s);
  rise_deg_s_.reset();
  if (norm <= 0.0) return;
  const double back_s = t_s - 2.0 * kPi / norm;  // one revolution at the present rate
  // The newest state at or before one revolution back; keep one before two revolutions
  // back, since the revolution lengthens as the target slows.
  while (omega_history_.size() > 2 && omega_history_[1].first <= t_s - 2.0 * (t_s - back_s)) omega_history_.pop_front();
  while (omega_history_.size() > kMaxOmegaHistory) omega_history_.pop_front();
  const std::pair<double, double>* then = nullptr;
  for (const auto& h : omega_history_) {
    if (h.first > back_s) break;
    then = &h;
  }
  if (then) rise_deg_s_ = w_deg_s - then->second;
}

void AlarmRules::on_status(const ServiceBeat& beat, std::uint64_t now_utc_ns) { heard_[beat.name] = {beat, now_utc_ns}; }

void AlarmRules::own_loop_stalled(std::uint64_t now_utc_ns) {
  for (auto& [name, h] : heard_) h.at_utc_ns = std::max(h.at_utc_ns, now_utc_ns);
}

std::map<std::string, AlarmRules::Condition> AlarmRules::conditions(std::uint64_t now) const {
  std::map<std::string, Condition> on;
  const Limits& l = limits_;
  if (l.transverse_rate_deg_s > 0.0 && transverse_deg_s_ && *transverse_deg_s_ > l.transverse_rate_deg_s)
    on["transverse_rate/omega_transverse"] = {"transverse_rate", "omega_transverse", "deg/s",
                                              "rate off the initial spin axis " + number(*transverse_deg_s_) +
                                                  " deg/s > limit " + number(l.transverse_rate_deg_s) + " deg/s",
                                              Level::Warning, *transverse_deg_s_, l.transverse_rate_deg_s};
  if (rise_deg_s_ && *rise_deg_s_ > l.omega_rising_deg_s)
    on["omega_rising/omega_magnitude"] = {"omega_rising", "omega_magnitude", "deg/s",
                                          "|omega| rose " + number(*rise_deg_s_) + " deg/s over the last revolution > limit " +
                                              number(l.omega_rising_deg_s) + " deg/s",
                                          Level::Warning, *rise_deg_s_, l.omega_rising_deg_s};
  const std::uint64_t silent_limit_ns = static_cast<std::uint64_t>(std::llround(l.silent_heartbeats * kHeartbeatPeriod_s * 1e9));
  for (const auto& [name, h] : heard_) {
    const ServiceBeat& b = h.beat;
    if (b.deadline_misses > l.deadline_misses)
      on["deadline_misses/" + name] = {"deadline_misses", name, "misses",
                                       name + " counted " + std::to_string(b.deadline_misses) + " deadline misses > limit " +
                                           std::to_string(l.deadline_misses),
                                       Level::Warning, static_cast<double>(b.deadline_misses),
                                       static_cast<double>(l.deadline_misses)};
    if (name == kRecorderName && b.samples_dropped > l.recorder_drops)
      on["recorder_drops/" + name] = {"recorder_drops", name, "samples",
                                      name + " dropped " + std::to_string(b.samples_dropped) + " samples > limit " +
                                          std::to_string(l.recorder_drops),
                                      Level::Warning, static_cast<double>(b.samples_dropped),
                                      static_cast<double>(l.recorder_drops)};
    if (b.state == kServiceFailed) {
      on["service_failed/" + name] = {"service_failed", name, "", name + " FAILED: " + b.detail, Level::Critical, 1.0, 0.0};
    } else if (b.state != kServiceStopping && now > h.at_utc_ns && now - h.at_utc_ns > silent_limit_ns) {
      const double silent_s = static_cast<double>(now - h.at_utc_ns) * 1e-9;
      on["service_silent/" + name] = {"service_silent", name, "s",
                                      name + " silent for " + number(silent_s) + " s > " + number(l.silent_heartbeats) +
                                          " heartbeats (" + number(l.silent_heartbeats * kHeartbeatPeriod_s) + " s)",
                                      Level::Critical, silent_s, l.silent_heartbeats * kHeartbeatPeriod_s};
    }
  }
  return on;
}

std::vector<Alarm> AlarmRules::evaluate(std::uint64_t now) {
  const auto on = conditions(now);
  std::vector<Alarm> changed;
  for (const auto& [id, c] : on) {
    auto it = alarms_.find(id);
    if (it != alarms_.end() && it->second.state != State::Cleared) {
      it->second.value = c.value;  // still on: the newest figure is kept, not published
      continue;
    }
    Alarm a;
    a.id = id;
    a.rule = c.rule;
    a.subject = c.subject;
    a.unit = c.unit;
    a.detail = c.detail;
    a.level = c.level;
    a.state = State::Raised;
    a.value = c.value;
    a.limit = c.limit;
    a.t_s = t_s_;
    a.raised_utc_ns = now;
    alarms_[id] = a;
    changed.push_back(a);
  }
  for (auto& [id, a] : alarms_) {
    if (a.state == State::Cleared || on.count(id)) continue;
    a.state = State::Cleared;
    a.cleared_utc_ns = now;
    a.t_s = t_s_;
    a.detail += "; cleared";
    changed.push_back(a);
  }
  return changed;
}

std::variant<Alarm, std::string> AlarmRules::acknowledge(const std::string& id, const std::string& op, std::uint64_t now) {
  auto it = alarms_.find(id);
  if (it == alarms_.end()) return "no alarm " + id;
  Alarm& a = it->second;
  if (a.acknowledged_utc_ns != 0) return "alarm " + id + " is acknowledged already (by " + a.acknowledged_by + ")";
  a.acknowledged_utc_ns = now;
  a.acknowledged_by = op;
  if (a.state == State::Raised) a.state = State::Acknowledged;
  a.t_s = t_s_;
  return a;
}

std::vector<Alarm> AlarmRules::alarms() const {
  std::vector<Alarm> out;
  for (const auto& [id, a] : alarms_) out.push_back(a);
  return out;
}

const char* level_name(Level level) {
  switch (level) {
    case Level::Watch: return "WATCH";
    case Level::Warning: return "WARNING";
    case Level::Critical: return "CRITICAL";
  }
  return "?";
}

const char* state_name(State state) {
  switch (state) {
    case State::Raised: return "RAISED";
    case State::Acknowledged: return "ACKNOWLEDGED";
    case State::Cleared: return "CLEARED";
  }
  return "?";
}

}  // namespace despin::console::alarms
