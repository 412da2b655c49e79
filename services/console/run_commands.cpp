#include "run_commands.hpp"

#include <chrono>
#include <nlohmann/json.hpp>

#include "cyclone/cyclone_topics.hpp"
#include "despin.h"  // idlc output: despin_RunControl, despin_OperatorAction

namespace despin::console {
namespace {

static_assert(static_cast<int>(RunCommandValue::Start) == despin_RUN_START);
static_assert(static_cast<int>(RunCommandValue::Stop) == despin_RUN_STOP);
static_assert(static_cast<int>(RunCommandValue::HoldFire) == despin_RUN_HOLD_FIRE);
static_assert(static_cast<int>(RunCommandValue::ReleaseFire) == despin_RUN_RELEASE_FIRE);

using ground::check;

dds_entity_t topic_of(dds_entity_t participant, const ground::CycloneTopic& t) {
  return check(dds_create_topic(participant, t.descriptor, std::string(t.topic).c_str(), nullptr, nullptr),
               "dds_create_topic " + std::string(t.topic));
}

HttpReply reply(int status, nlohmann::json j) { return {status, j.dump()}; }

}  // namespace

RunCommands::RunCommands(dds_entity_t participant, CommandToken token) : token_(std::move(token)), participant_(participant) {
  const auto& control = ground::cyclone_topic("despin_RunControl");

  control_topic_ = topic_of(participant, control);
  action_topic_ = topic_of(participant, ground::cyclone_topic("despin_OperatorAction"));
  dds_qos_t* rq = ground::reader_qos(control);
  control_reader_ = check(dds_create_reader(participant, control_topic_, rq, nullptr), "RunControl reader");
  dds_delete_qos(rq);
  control_writer_ = make_control_writer();
  action_writer_ = make_action_writer();
}

dds_entity_t RunCommands::make_action_writer() {
  dds_qos_t* q = ground::writer_qos(ground::cyclone_topic("despin_OperatorAction"));
  const dds_entity_t w = check(dds_create_writer(participant_, action_topic_, q, nullptr), "OperatorAction writer");
  dds_delete_qos(q);
  return w;
}

RunCommands::~RunCommands() = default;  // the participant owns (and deletes) the entities

dds_entity_t RunCommands::make_control_writer() {
  dds_qos_t* q = ground::writer_qos(ground::cyclone_topic("despin_RunControl"));
  // 16, not the latched 1: a command followed within milliseconds by the next (RELEASE FIRE,
  // PAUSE) must still reach every reader; a restarted service gets these, all valid in order.
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 16);
  const dds_entity_t w = check(dds_create_writer(participant_, control_topic_, q, nullptr), "RunControl writer");
  dds_delete_qos(q);
  check(dds_get_instance_handle(w, &own_writer_), "RunControl writer handle");
  return w;
}

void RunCommands::take_run_control() {
  for (;;) {
    void* samples[16] = {};
    dds_sample_info_t infos[16];
    const dds_return_t n = dds_take(control_reader_, samples, infos, 16, 16);
    if (n <= 0) return;
    bool run_over = false;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* c = static_cast<const despin_RunControl*>(samples[i]);
      const bool ours = infos[i].publication_handle == own_writer_;
      if (!ours && c->target_id) run_.target_id = c->target_id;
      run_.apply(static_cast<RunCommandValue>(c->command), c->fire_held, !ours);
      run_over |= !ours && c->command == despin_RUN_STOP;
    }
    dds_return_loan(control_reader_, samples, n);
    if (run_over) {  // nothing of this run's commands may reach the next one or its recording
      dds_delete(control_writer_);
      control_writer_ = make_control_writer();
      dds_delete(action_writer_);
      action_writer_ = make_action_writer();
    }
  }
}

void RunCommands::poll() {
  std::lock_guard lock(mutex_);
  take_run_control();
}

void RunCommands::publish_action(const CommandRequest& r, bool accepted, std::uint64_t rc_seq, const std::string& reason,
                                 const std::string& alarm_id) {
  despin_OperatorAction a{};
  a.seq = ++action_seq_;
  a.time_utc_ns = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
  a.target_id = const_cast<char*>(run_.target_id.c_str());
  a.operator_name = const_cast<char*>(r.operator_name.c_str());
  a.command = static_cast<despin_RunCommand>(r.command);
  a.accepted = accepted;
  a.run_control_seq = rc_seq;
  a.reason = const_cast<char*>(reason.c_str());
  a.kind = alarm_id.empty() ? despin_ACTION_RUN_COMMAND : despin_ACTION_ACKNOWLEDGE_ALARM;
  a.alarm_id = const_cast<char*>(alarm_id.c_str());
  check(dds_write(action_writer_, &a), "dds_write OperatorAction");
}

std::uint64_t RunCommands::publish_acknowledgement(const std::string& operator_name, const std::string& alarm_id,
                                                   bool accepted, const std::string& reason) {
  std::lock_guard lock(mutex_);
  take_run_control();
  publish_action(CommandRequest{RunCommandValue::Start, operator_name}, accepted, 0, reason, alarm_id);
  return action_seq_;
}

HttpReply RunCommands::handle(std::string_view authorization, std::string_view body) {
  std::lock_guard lock(mutex_);
  if (!token_.accepts(authorization)) {
    ++counters_.unauthorized;
    return reply(401, {{"accepted", false},
                       {"reason", "missing or wrong bearer token (Authorization: Bearer <the token in the file "
                                  "despin-console printed at start>)"}});
  }
  CommandRequest r;
  try {
    r = parse_command_request(body);
  } catch (const std::invalid_argument& e) {
    ++counters_.malformed;
    return reply(400, {{"accepted", false}, {"reason", e.what()}});
  }
  take_run_control();
  nlohmann::json out{{"command", command_name(r.command)}, {"operator", r.operator_name}, {"target_id", run_.target_id}};
  if (const std::string why = refusal(run_, r.command); !why.empty()) {
    ++counters_.refused;
    publish_action(r, false, 0, why);
    out.update({{"accepted", false}, {"reason", why}, {"action_seq", action_seq_}});
    return reply(409, out);
  }
  RunView after = run_;
  after.apply(r.command, false, false);
  despin_RunControl c{};
  c.seq = ++control_seq_;
  c.t_s = 0.0;  // like the supervisor's: commands are not on the mission clock
  c.target_id = const_cast<char*>(run_.target_id.c_str());
  c.command = static_cast<despin_RunCommand>(r.command);
  c.fire_held = after.fire_held;
  check(dds_write(control_writer_, &c), "dds_write RunControl");
  run_ = after;  // our own sample comes back too; applying it again changes nothing
  ++counters_.accepted;
  publish_action(r, true, c.seq, "");
  out.update({{"accepted", true}, {"run_control_seq", c.seq}, {"action_seq", action_seq_}});
  return reply(200, out);
}

RunView RunCommands::view() {
  std::lock_guard lock(mutex_);
  take_run_control();
  return run_;
}

RunCommands::Counters RunCommands::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

}  // namespace despin::console
