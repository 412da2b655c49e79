// despin-replay's core: republishes the messages of an MCAP recording on their original
// despin topics over Cyclone DDS, the recorded CDR bytes unchanged
// (ddsi_serdata_from_ser_iov + dds_writecdr), at the recorded log-time pacing divided by
// rate, or as fast as possible; optionally only some topics, a time window, in a loop.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <map>
#include <string>

#include "mcap/reader.hpp"

namespace despin::ground {

struct ReplayOptions {
  double rate = 1.0;                   // > 0: 2 = twice as fast as recorded
  bool as_fast_as_possible = false;   // still waits for acknowledgments every 32 samples
  std::string topics;                  // comma-separated, "" = every despin topic in the file
  double start_s = 0.0;                // window, seconds after the first message's log time
  double end_s = std::numeric_limits<double>::infinity();
  bool loop = false;                   // repeat until stop is set
  int wait_for_readers = 0;            // before publishing, wait for this many matched
  double wait_timeout_s = 10.0;        //   readers on every replayed topic (0: do not wait)
  std::string security_dir;            // --security-dir: DDS Security as despin-replay ("" = none)
  // --partition: the replay publishes on this partition, which no live service reads, so it
  // can never drive a live run. --live: "" (the services' default partition), refused while a
  // live run is on the domain (a service heartbeat other than STOPPING / FAILED).
  std::string partition = "despin-replay";
  double live_probe_s = 1.5;           // how long --live listens for heartbeats first (4 Hz)
  const std::atomic<bool>* stop = nullptr;
};

struct ReplayReport {
  std::uint64_t published = 0;
  std::uint64_t loops = 0;
  std::map<std::string, std::uint64_t> per_topic;
  std::uint64_t skipped_foreign = 0;   // messages of non-despin or non-cdr channels
};

// Throws std::invalid_argument for bad options (naming the option and its allowed
// range) and std::runtime_error for DDS failures.
ReplayReport replay(const mcap::Reader& recording, const ReplayOptions& options);

}  // namespace despin::ground
