// The operator's alarms on DDS (docs/console.md, "Alarms"): despin-console watches the run
// (TwinState, every ServiceStatus heartbeat, the ScenarioAnnouncement with the alarm limits)
// with typed Cyclone readers, applies the rules of alarm_rules.hpp every 50 ms and publishes
// each change of an alarm as a despin_Alarm sample (topology profile despin_log, so the
// recorder and a late console get them). POST /api/alarm/acknowledge, with the operator's
// bearer token, acknowledges one: a new Alarm sample (ACKNOWLEDGED, who, when) and an
// OperatorAction (kind ACTION_ACKNOWLEDGE_ALARM) through run_commands.hpp; 401 without the
// token (nothing published), 400 for a malformed body, 409 for an unknown or already
// acknowledged alarm (recorded as a refused OperatorAction).
#pragma once

#include <dds/dds.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>

#include "alarm_rules.hpp"
#include "command_token.hpp"
#include "run_commands.hpp"
#include "ws_server.hpp"

namespace despin::console {

class AlarmWatch {
 public:
  // Entities on `participant` (which owns them); `commands` publishes the OperatorActions and
  // must outlive the watch. Starts the watch thread.
  AlarmWatch(dds_entity_t participant, CommandToken token, RunCommands& commands);
  ~AlarmWatch();  // stops the thread
  AlarmWatch(const AlarmWatch&) = delete;
  AlarmWatch& operator=(const AlarmWatch&) = delete;

  HttpReply acknowledge(std::string_view authorization, std::string_view body);  // any thread
  void stop();

  struct Counters {
    std::uint64_t published = 0, acknowledged = 0, refused = 0, unauthorized = 0, malformed = 0;
  };
  Counters counters() const;
  // This run's last TwinState and each service's last heartbeat, as taken (every kPeriod;
  // GET /api/run).
  LiveView live() const;

 private:
  void loop();
  void take();                                   // mutex held
  void publish(const alarms::Alarm& a);          // mutex held
  dds_entity_t make_alarm_writer();

  mutable std::mutex mutex_;
  CommandToken token_;
  RunCommands& commands_;
  dds_entity_t participant_;
  dds_entity_t state_reader_ = 0, status_reader_ = 0, scenario_reader_ = 0;
  dds_entity_t alarm_topic_ = 0, alarm_writer_ = 0;
  alarms::AlarmRules rules_;
  std::string target_id_;
  dds_instance_handle_t announcer_ = 0;  // the writer of the last ScenarioAnnouncement taken (0: none yet)
  std::uint64_t seq_ = 0;
  std::optional<TwinView> twin_;
  std::map<std::string, ServiceView> services_;
  Counters counters_;
  std::atomic<bool> stop_{false};
  std::mutex wake_mutex_;             // stop() ends the loop's wait at once (the console's exit is on
  std::condition_variable wake_;      // the run's stop path: docs/console.md, "Performance")
  std::thread thread_;
};

}  // namespace despin::console
