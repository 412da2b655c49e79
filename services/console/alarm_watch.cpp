#include "alarm_watch.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cyclone/cyclone_topics.hpp"
#include "despin.h"  // idlc output: despin_Alarm, despin_TwinState, despin_ServiceStatus, ...

namespace despin::console {
namespace {

static_assert(static_cast<int>(alarms::Level::Critical) == despin_ALARM_CRITICAL);
static_assert(static_cast<int>(alarms::State::Cleared) == despin_ALARM_CLEARED);
static_assert(alarms::kServiceStopping == static_cast<std::uint32_t>(despin_SERVICE_STOPPING) &&
              alarms::kServiceFailed == static_cast<std::uint32_t>(despin_SERVICE_FAILED));

using ground::check;
constexpr auto kPeriod = std::chrono::milliseconds(50);
constexpr std::uint32_t kTake = 64;

std::uint64_t now_utc_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

dds_entity_t reader_of(dds_entity_t participant, std::string_view name) {
  const auto& t = ground::cyclone_topic(name);
  const dds_entity_t topic = check(dds_create_topic(participant, t.descriptor, std::string(t.topic).c_str(), nullptr, nullptr),
                                   "dds_create_topic " + std::string(t.topic));
  dds_qos_t* q = ground::reader_qos(t);  // the recorder's: deep, transient-local
  const dds_entity_t r = check(dds_create_reader(participant, topic, q, nullptr), std::string(name) + " reader");
  dds_delete_qos(q);
  return r;
}

// Takes every sample of `reader` and hands the valid ones to f(const T&).
template <class T, class F>
void take_all(dds_entity_t reader, F&& f) {
  for (;;) {
    void* samples[kTake] = {};
    dds_sample_info_t infos[kTake];
    const dds_return_t n = dds_take(reader, samples, infos, kTake, kTake);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i)
      if (infos[i].valid_data) f(*static_cast<const T*>(samples[i]));
    dds_return_loan(reader, samples, n);
  }
}

HttpReply reply(int status, const nlohmann::json& j) { return {status, j.dump()}; }

nlohmann::json to_json(const alarms::Alarm& a) {
  return {{"alarm_id", a.id}, {"rule", a.rule}, {"subject", a.subject}, {"level", alarms::level_name(a.level)},
          {"state", alarms::state_name(a.state)}, {"value", a.value}, {"limit", a.limit}, {"unit", a.unit},
          {"acknowledged_by", a.acknowledged_by}, {"detail", a.detail}};
}

}  // namespace

AlarmWatch::AlarmWatch(dds_entity_t participant, CommandToken token, RunCommands& commands)
    : token_(std::move(token)), commands_(commands), participant_(participant) {
  state_reader_ = reader_of(participant, "despin_TwinState");
  status_reader_ = reader_of(participant, "despin_ServiceStatus");
  scenario_reader_ = reader_of(participant, "despin_ScenarioAnnouncement");
  const auto& t = ground::cyclone_topic("despin_Alarm");
  alarm_topic_ = check(dds_create_topic(participant, t.descriptor, std::string(t.topic).c_str(), nullptr, nullptr),
                       "dds_create_topic despin_Alarm");
  alarm_writer_ = make_alarm_writer();
  thread_ = std::thread([this] { loop(); });
}

AlarmWatch::~AlarmWatch() { stop(); }  // the participant owns (and deletes) the entities

void AlarmWatch::stop() {
  {
    std::lock_guard lock(wake_mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

dds_entity_t AlarmWatch::make_alarm_writer() {
  dds_qos_t* q = ground::writer_qos(ground::cyclone_topic("despin_Alarm"));
  const dds_entity_t w = check(dds_create_writer(participant_, alarm_topic_, q, nullptr), "Alarm writer");
  dds_delete_qos(q);
  return w;
}

void AlarmWatch::loop() {
  auto last = std::chrono::steady_clock::now();
  while (!stop_) {
    {
      std::lock_guard lock(mutex_);
      try {
        const auto now = std::chrono::steady_clock::now();
        // A gap of more than one heartbeat period: this thread was starved or frozen, and the
        // heartbeats of the gap may still be queued. Their silence is judged from now.
        if (now - last > std::chrono::duration<double>(alarms::kHeartbeatPeriod_s)) rules_.own_loop_stalled(now_utc_ns());
        last = now;
        take();
        for (const auto& a : rules_.evaluate(now_utc_ns())) publish(a);
      } catch (const std::exception& e) {  // a DDS call failed: said, the console goes on
        std::cerr << "despin-console: alarms: " << e.what() << "\n";
      }
    }
    std::unique_lock lock(wake_mutex_);
    wake_.wait_for(lock, kPeriod, [this] { return stop_.load(); });
  }
}

void AlarmWatch::take() {
  // Each run's supervisor announces from a writer of its own, and may announce twice (once
  // more for the recorder): a new run is a new writer. The first run this console sees keeps
  // the heartbeats heard before its announcement arrived (they are its services').
  bool announced = false, new_run = false;
  std::string scenario_text;
  for (;;) {
    void* samples[kTake] = {};
    dds_sample_info_t infos[kTake];
    const dds_return_t n = dds_take(scenario_reader_, samples, infos, kTake, kTake);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto& s = *static_cast<const despin_ScenarioAnnouncement*>(samples[i]);
      announced = true;
      new_run = new_run || (announcer_ != 0 && infos[i].publication_handle != announcer_);
      announcer_ = infos[i].publication_handle;
      scenario_text = s.scenario_text ? s.scenario_text : "";
      target_id_ = s.target_id ? s.target_id : "";
    }
    dds_return_loan(scenario_reader_, samples, n);
  }
  if (announced) {
    alarms::Limits limits = alarms::default_limits();
    try {
      limits = alarms::limits_from_scenario_text(scenario_text);
    } catch (const std::exception& e) {
      std::cerr << "despin-console: alarms: " << e.what() << "; the default limits apply\n";
    }
    if (!new_run) {
      rules_.set_limits(limits);
    } else {
      // The old run's alarms clear on the old writer; the new run's recording starts without them.
      rules_.new_run(limits);
      twin_.reset();
      services_.clear();
      for (const auto& a : rules_.evaluate(now_utc_ns())) publish(a);
      dds_delete(alarm_writer_);
      alarm_writer_ = make_alarm_writer();
    }
  }
  take_all<despin_TwinState>(state_reader_, [&](const despin_TwinState& s) {
    rules_.on_twin_state(s.seq, s.t_s, {s.omega_BN_B_rad_s[0], s.omega_BN_B_rad_s[1], s.omega_BN_B_rad_s[2]});
    twin_ = TwinView{s.seq, s.pulses_applied, s.t_s, s.hold, s.end_of_run};
  });
  const std::uint64_t now = now_utc_ns();
  take_all<despin_ServiceStatus>(status_reader_, [&](const despin_ServiceStatus& s) {
    alarms::ServiceBeat b;
    b.name = s.service_name ? s.service_name : "";
    b.state = static_cast<std::uint32_t>(s.state);
    b.deadline_misses = s.deadline_misses;
    b.samples_dropped = s.samples_dropped;
    b.detail = s.detail ? s.detail : "";
    rules_.on_status(b, now);
    services_[b.name] = ServiceView{b.name, b.state, s.last_seq};
  });
}

void AlarmWatch::publish(const alarms::Alarm& a) {
  despin_Alarm s{};
  s.seq = ++seq_;
  s.t_s = a.t_s;
  s.alarm_id = const_cast<char*>(a.id.c_str());
  s.target_id = const_cast<char*>(target_id_.c_str());
  s.rule = const_cast<char*>(a.rule.c_str());
  s.subject = const_cast<char*>(a.subject.c_str());
  s.level = static_cast<despin_AlarmLevel>(a.level);
  s.state = static_cast<despin_AlarmState>(a.state);
  s.value = a.value;
  s.limit = a.limit;
  s.unit = const_cast<char*>(a.unit.c_str());
  s.raised_utc_ns = a.raised_utc_ns;
  s.acknowledged_utc_ns = a.acknowledged_utc_ns;
  s.cleared_utc_ns = a.cleared_utc_ns;
  s.acknowledged_by = const_cast<char*>(a.acknowledged_by.c_str());
  s.detail = const_cast<char*>(a.detail.c_str());
  check(dds_write(alarm_writer_, &s), "dds_write Alarm");
  ++counters_.published;
  std::cerr << "despin-console: alarm " << alarms::level_name(a.level) << " " << alarms::state_name(a.state) << " " << a.id
            << (a.acknowledged_by.empty() ? "" : " (acknowledged by " + a.acknowledged_by + ")") << ": " << a.detail << "\n";
}

HttpReply AlarmWatch::acknowledge(std::string_view authorization, std::string_view body) {
  std::lock_guard lock(mutex_);
  if (!token_.accepts(authorization)) {
    ++counters_.unauthorized;
    return reply(401, {{"acknowledged", false},
                       {"reason", "missing or wrong bearer token (Authorization: Bearer <the token in the file "
                                  "despin-console printed at start>)"}});
  }
  AcknowledgeRequest r;
  try {
    r = parse_acknowledge_request(body);
  } catch (const std::invalid_argument& e) {
    ++counters_.malformed;
    return reply(400, {{"acknowledged", false}, {"reason", e.what()}});
  }
  auto result = rules_.acknowledge(r.alarm_id, r.operator_name, now_utc_ns());
  if (auto* why = std::get_if<std::string>(&result)) {
    ++counters_.refused;
    const auto action = commands_.publish_acknowledgement(r.operator_name, r.alarm_id, false, *why);
    return reply(409, {{"acknowledged", false}, {"alarm_id", r.alarm_id}, {"reason", *why}, {"action_seq", action}});
  }
  const auto& a = std::get<alarms::Alarm>(result);
  publish(a);
  ++counters_.acknowledged;
  const auto action = commands_.publish_acknowledgement(r.operator_name, r.alarm_id, true, "");
  nlohmann::json out = to_json(a);
  out.update({{"acknowledged", true}, {"alarm_seq", seq_}, {"action_seq", action}});
  return reply(200, out);
}

LiveView AlarmWatch::live() const {
  std::lock_guard lock(mutex_);
  LiveView v{twin_, {}};
  for (const auto& [name, s] : services_) v.services.push_back(s);
  return v;
}

AlarmWatch::Counters AlarmWatch::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

}  // namespace despin::console
