#include "console.hpp"

#include <chrono>
#include <nlohmann/json.hpp>

#include "mcap/despin_schemas.hpp"
#include "topology/topology.hpp"

namespace despin::console {

namespace {
// A topic some process of the run publishes (run_participants.hpp: not the supervisor's, not ours).
bool published_by_the_run(std::string_view type) {
  for (const auto& p : topology::despin_topology().process())
    if (is_run_process(p.name()) && topology::publishes(p, type)) return true;
  return false;
}
}  // namespace

Console::Console(ConsoleOptions options) : opt_(std::move(options)) {
  const auto selected = ground::select_topics(opt_.topics);
  std::uint32_t id = 0;
  for (const ground::CycloneTopic* t : selected) {
    const mcap::Schema schema = mcap::despin_schema(t->type);
    auto c = std::make_unique<Channel>();
    c->info = ChannelInfo{++id, std::string(t->topic), "cdr", schema.name, schema.data, schema.encoding};
    c->run_output = published_by_the_run(t->type);
    channels_.push_back(std::move(c));
  }
  session_id_ = std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
  if (opt_.mcap_path.empty()) {
    if (!opt_.token) throw std::logic_error("despin-console: a live console needs its command token");
    participant_ = ground::create_participant(opt_.security_dir, "despin-console");
    try {
      nudger_ = std::make_unique<ground::DiscoveryNudger>(participant_);
      commands_ = std::make_unique<RunCommands>(participant_, *opt_.token);
      alarms_ = std::make_unique<AlarmWatch>(participant_, *opt_.token, *commands_);
      participants_ = std::make_unique<RunParticipants>(participant_);
    } catch (...) {
      delete_participant();
      throw;
    }
  }
  if (!opt_.mcap_path.empty())  // before the server: its parameter hook controls it (not started yet)
    playback_ = std::make_unique<McapPlayback>(
        opt_.mcap_path, opt_.mcap_rate,
        [this](const std::string& topic, std::uint64_t log_ns, const std::vector<std::uint8_t>& b) {
          if (derived_->on_recorded(topic, log_ns, b)) return;
          for (auto& c : channels_)
            if (c->info.topic == topic) return forward(*c, log_ns, b);
        },
        [this] { server_->clear_history(); });
  if (playback_ && opt_.mcap_paused) playback_->set_paused(true);
  try {
    ServerHooks hooks{[this] { return greeting(); }, [this](std::uint32_t id) { return advertised(id); },
                      [this](std::string_view a, std::string_view b) { return command(a, b); },
                      [this](std::string_view a, std::string_view b) { return acknowledge(a, b); }, {},
                      [this] { return run_status(); }};
    if (playback_)
      hooks.client_text = [this](std::string_view text) { return handle_parameter_request(text, *playback_); };
    server_ = std::make_unique<WsServer>(opt_.server, std::move(hooks));
  } catch (...) {
    if (alarms_) alarms_->stop();
    if (participant_) delete_participant();
    throw;
  }
  const auto first_derived = static_cast<std::uint32_t>(channels_.size() + 1);
  if (playback_) {
    // A recording made with the derived channels is served as recorded; an older one is derived.
    bool recorded = false;
    for (const auto& d : foxglove::derived_channels()) recorded |= playback_->has_topic(d.topic);
    derived_ = std::make_unique<DerivedFeed>(first_derived, *server_, !recorded);
    playback_->start();
    return;
  }
  derived_ = std::make_unique<DerivedFeed>(first_derived, *server_, true);
  try {
    readers_ = std::make_unique<ground::RawSampleReaders>(
        participant_, selected, [this](std::size_t i, std::vector<ground::RawSample>&& b) { on_samples(i, std::move(b)); },
        opt_.take_interval);
  } catch (...) {
    alarms_->stop();
    delete_participant();
    throw;
  }
  readers_->start();
}

Console::~Console() { stop(); }

void Console::delete_participant() {
  nudger_.reset();  // its reader and thread first
  dds_delete(participant_);
}

void Console::stop() {
  if (stopped_) return;
  stopped_ = true;
  if (playback_) playback_->stop();
  if (readers_) {
    readers_->stop();
    alarms_->stop();
    delete_participant();
  }
  server_->stop();
}

std::vector<std::string> Console::greeting() const {
  std::vector<ChannelInfo> on;
  for (const auto& c : channels_)
    if (c->advertised) on.push_back(c->info);
  if (derived_) on.insert(on.end(), derived_->channels().begin(), derived_->channels().end());
  // --mcap: playback control through the protocol's parameters (playback_parameters.hpp).
  return {server_info_json("despin-console", session_id_, playback_ ? std::vector<std::string>{"parameters"} : std::vector<std::string>{}),
          advertise_json(on)};
}

bool Console::advertised(std::uint32_t id) const {
  if (derived_ && derived_->owns(id)) return true;
  return id >= 1 && id <= channels_.size() && channels_[id - 1]->advertised;
}

// A take's batch of one topic goes to the I/O thread in one hand-over (raw and derived, in order).
void Console::on_samples(std::size_t i, std::vector<ground::RawSample>&& batch) {
  std::vector<OutgoingSample> out;
  out.reserve(batch.size() * 2);
  for (auto& s : batch) collect(*channels_[i], s.log_time_ns, std::move(s.data), out);
  server_->publish(std::move(out));
}

void Console::forward(Channel& c, std::uint64_t log_time_ns, std::vector<std::uint8_t> bytes) {
  std::vector<OutgoingSample> out;
  collect(c, log_time_ns, std::move(bytes), out);
  server_->publish(std::move(out));
}

void Console::collect(Channel& c, std::uint64_t log_time_ns, std::vector<std::uint8_t>&& bytes,
                      std::vector<OutgoingSample>& out) {
  ++c.received;
  if (derived_) derived_->on_raw(c.info.topic, bytes, log_time_ns, out);  // what it derives, then the sample
  if (!c.advertised) return;  // a late sample of a topic already gone: nobody can be subscribed
  out.push_back({c.info.id, log_time_ns, std::make_shared<const std::vector<std::uint8_t>>(std::move(bytes))});
}

HttpReply Console::command(std::string_view authorization, std::string_view body) {
  if (!commands_) return {503, R"({"accepted":false,"reason":"despin-console --mcap serves a recording: there is no run to command"})"};
  try {
    return commands_->handle(authorization, body);
  } catch (const std::exception& e) {  // a DDS write failed: said, the console goes on
    return {503, nlohmann::json{{"accepted", false}, {"reason", e.what()}}.dump()};
  }
}

HttpReply Console::acknowledge(std::string_view authorization, std::string_view body) {
  if (!alarms_) return {503, R"({"acknowledged":false,"reason":"despin-console --mcap serves a recording: its alarms are as recorded"})"};
  try {
    return alarms_->acknowledge(authorization, body);
  } catch (const std::exception& e) {  // a DDS write failed: said, the console goes on
    return {503, nlohmann::json{{"acknowledged", false}, {"reason", e.what()}}.dump()};
  }
}

HttpReply Console::run_status() {
  if (!commands_) return {503, R"({"state":"none","reason":"despin-console --mcap serves a recording: there is no live run"})"};
  return {200, run_status_json(commands_->view(), alarms_->live())};
}

std::optional<AlarmWatch::Counters> Console::alarm_counters() const {
  if (!alarms_) return std::nullopt;
  return alarms_->counters();
}

std::optional<RunCommands::Counters> Console::command_counters() const {
  if (!commands_) return std::nullopt;
  return commands_->counters();
}

void Console::poll() {
  if (playback_) return;
  commands_->poll();  // a recording: every channel stays advertised, its history is the file's
  server_->history().prune(static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count()));
  for (std::size_t i = 0; i < channels_.size(); ++i) {
    Channel& c = *channels_[i];
    const int writers = readers_->matched_writers(i);
    if (writers > 0) {
      c.had_writers = true;
      if (!c.advertised.exchange(true)) server_->send_text_all(advertise_json({c.info}));
    } else if (c.had_writers && server_->history().count(c.info.id) == 0 && c.advertised.exchange(false)) {
      server_->unadvertise(c.info.id);
    }
  }
}

int Console::run_writers() const {
  int n = 0;
  if (readers_)
    for (std::size_t i = 0; i < channels_.size(); ++i)
      if (channels_[i]->run_output) n += readers_->matched_writers(i);
  return n;
}

std::vector<std::string> Console::run_participants() const {
  return participants_ && !stopped_ ? participants_->alive() : std::vector<std::string>{};
}

std::vector<ChannelCounters> Console::counters() const {
  std::vector<ChannelCounters> out;
  for (std::size_t i = 0; i < channels_.size(); ++i)
    out.push_back({channels_[i]->info.topic, channels_[i]->received.load(), readers_ ? readers_->matched_writers(i) : 0,
                   channels_[i]->advertised.load()});
  return out;
}

}  // namespace despin::console
