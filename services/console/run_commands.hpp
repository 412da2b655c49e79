// The operator's commands on the DDS side (docs/console.md, "Commands"): POST /api/command,
// authenticated with the bearer token of command_token.hpp, becomes a RunControl sample of
// despin-console (a RunControl publisher of the topology, so the services' writer filter and
// the DDS Security permissions accept it) and an OperatorAction sample (who, what, when,
// accepted or refused with the reason), which the recorder records. What the run's state
// allows is judged from the RunControl samples seen on the domain (operator_commands.hpp).
// A request without the token, or with a wrong one, gets 401 and publishes nothing.
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <mutex>
#include <string>
#include <string_view>

#include "command_token.hpp"
#include "operator_commands.hpp"
#include "ws_server.hpp"

namespace despin::console {

class RunCommands {
 public:
  RunCommands(dds_entity_t participant, CommandToken token);
  ~RunCommands();
  RunCommands(const RunCommands&) = delete;
  RunCommands& operator=(const RunCommands&) = delete;

  // The answer to POST /api/command (any thread).
  HttpReply handle(std::string_view authorization, std::string_view body);
  // Follows the run: after the supervisor's STOP (the run is over) the console's RunControl
  // and OperatorAction writers are made afresh, so their history (the latched last command,
  // the actions) never reaches the next run or its recording.
  void poll();

  // An operator's alarm acknowledgement as an OperatorAction (kind ACTION_ACKNOWLEDGE_ALARM,
  // the console's one action counter); returns its seq (any thread).
  std::uint64_t publish_acknowledgement(const std::string& operator_name, const std::string& alarm_id, bool accepted,
                                        const std::string& reason);

  struct Counters {
    std::uint64_t accepted = 0, refused = 0, unauthorized = 0, malformed = 0;
  };
  Counters counters() const;
  // The run as the RunControl samples seen so far tell it (any thread; GET /api/run).
  RunView view();

 private:
  void take_run_control();  // mutex held
  void publish_action(const CommandRequest& r, bool accepted, std::uint64_t rc_seq, const std::string& reason,
                      const std::string& alarm_id = "");
  dds_entity_t make_control_writer();
  dds_entity_t make_action_writer();

  mutable std::mutex mutex_;
  CommandToken token_;
  dds_entity_t participant_;
  dds_entity_t control_topic_ = 0, action_topic_ = 0;
  dds_entity_t control_reader_ = 0, control_writer_ = 0, action_writer_ = 0;
  dds_instance_handle_t own_writer_ = 0;
  RunView run_;
  std::uint64_t control_seq_ = 0, action_seq_ = 0;
  Counters counters_;
};

}  // namespace despin::console
