// despin-console's core: Cyclone DDS readers take every despin topic as raw CDR (the
// recorder's path, cyclone/raw_sample_readers.hpp) and a Foxglove WebSocket server
// (ws_server.hpp) forwards each sample, unchanged, to the clients subscribed to its channel.
// Channels are the topology's topics (ids 1..n in topology order), encoding "cdr",
// schemaEncoding "omgidl", schema = the whole idl/despin.idl, the MCAP recording's schemas
// (mcap/despin_schemas.hpp). Every channel is advertised from the start, so a client can
// subscribe before the run begins. A new subscription first gets the channel's history (the
// ring buffer of ws_server/history.hpp: the last --history seconds), then live samples. A
// channel whose writers were all matched and then all went away is unadvertised once its
// history has expired too (a page opened after the run still shows it), and advertised
// again (same id) when a writer returns.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "alarm_watch.hpp"
#include "cyclone/discovery_nudger.hpp"
#include "cyclone/raw_sample_readers.hpp"
#include "derived_feed.hpp"
#include "foxglove_protocol.hpp"
#include "mcap_playback.hpp"
#include "run_commands.hpp"
#include "run_participants.hpp"
#include "ws_server.hpp"

namespace despin::console {

struct ConsoleOptions {
  ServerOptions server;
  std::string topics;        // comma-separated, "" = every topic
  std::string security_dir;  // DDS Security as despin-console; "" = none
  std::string mcap_path;     // --mcap: serve this recording instead of the domain (mcap_playback.hpp)
  double mcap_rate = 1.0;    // --rate: playback speed over the recorded pacing (0: as fast as possible)
  bool mcap_paused = false;  // --paused: the playback starts paused (play from the page or Foxglove)
  std::optional<CommandToken> token;  // live: the operator's command token (run_commands.hpp)
  // live: the DDS samples are taken in batches at most this often (raw_sample_readers.hpp):
  // one wake-up per batch instead of per sample, the console's CPU per pulse (docs/console.md).
  std::chrono::milliseconds take_interval{20};
};

struct ChannelCounters {
  std::string topic;
  std::uint64_t received = 0;  // samples taken from DDS
  int writers = 0;             // matched writers now
  bool advertised = true;
};

class Console {
 public:
  explicit Console(ConsoleOptions options);
  ~Console();
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  // Expires old history and follows the writers of each topic: unadvertises a topic whose
  // writers all left and whose history is empty, advertises it again when a writer
  // returns. Call it periodically (the CLI: every 200 ms).
  void poll();
  std::uint16_t port() const { return server_->port(); }
  std::vector<ChannelCounters> counters() const;
  ServerStats server_stats() const { return server_->stats(); }
  // The operator's commands (live only).
  std::optional<RunCommands::Counters> command_counters() const;
  // The alarms raised from the scenario's limits (live only; alarm_watch.hpp).
  std::optional<AlarmWatch::Counters> alarm_counters() const;
  // The derived Foxglove channels (derived_feed.hpp): messages published.
  std::uint64_t derived_published() const { return derived_ ? derived_->published() : 0; }
  // Writers matched now on the topics that a process other than the supervisor (despin) and
  // the console publishes (the topology): the services', the plant's, the recorder's outputs.
  // 0 once they have all left; Cyclone drops a writer's match only after everything it
  // delivered is in the reader, so the final take then has their last samples. --mcap: 0.
  int run_writers() const;
  // The run's other processes still on the domain as participants (run_participants.hpp):
  // a writer whose announcement Cyclone dropped is not among the matched ones until Fast DDS
  // repeats it, but its participant is. --mcap: none.
  std::vector<std::string> run_participants() const;
  void stop();

 private:
  struct Channel {
    ChannelInfo info;
    std::atomic<bool> advertised{true};
    std::atomic<std::uint64_t> received{0};
    bool had_writers = false;
    bool run_output = false;  // published by a process other than despin and despin-console
  };
  std::vector<std::string> greeting() const;
  bool advertised(std::uint32_t id) const;
  void on_samples(std::size_t i, std::vector<ground::RawSample>&& batch);
  void forward(Channel& c, std::uint64_t log_time_ns, std::vector<std::uint8_t> bytes);
  // One sample into `out` (raw, then what it derives), for one publish per batch.
  void collect(Channel& c, std::uint64_t log_time_ns, std::vector<std::uint8_t>&& bytes, std::vector<OutgoingSample>& out);

  ConsoleOptions opt_;
  std::vector<std::unique_ptr<Channel>> channels_;   // index = channel id - 1
  HttpReply command(std::string_view authorization, std::string_view body);
  HttpReply acknowledge(std::string_view authorization, std::string_view body);
  HttpReply run_status();

  dds_entity_t participant_ = 0;                     // deleted by stop(), after the readers
  std::unique_ptr<ground::DiscoveryNudger> nudger_;  // live: its announcements (cyclone/discovery_nudger.hpp)
  void delete_participant();
  std::unique_ptr<RunCommands> commands_;            // live: before the server, entities owned by participant_
  std::unique_ptr<AlarmWatch> alarms_;               // live: after commands_ (it publishes through it)
  std::unique_ptr<RunParticipants> participants_;    // live: its reader owned by participant_
  std::unique_ptr<WsServer> server_;                 // before the readers, stopped after them
  std::unique_ptr<DerivedFeed> derived_;             // after the server, before the readers
  std::unique_ptr<ground::RawSampleReaders> readers_;   // live: the domain
  std::unique_ptr<McapPlayback> playback_;              // or --mcap: a recording
  std::string session_id_;
  bool stopped_ = false;
};

}  // namespace despin::console
