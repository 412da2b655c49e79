// despin-replay FILE: republishes a despin MCAP recording on Cyclone DDS.
//   despin-replay FILE [--rate R | --as-fast-as-possible] [--topics A,B] [--start S]
//                 [--end S] [--loop] [--wait-readers N [--wait-timeout S]] [--ignore-crc]
//                 [--partition NAME | --live]
// Prints one JSON line (published per topic) at the end; stops on SIGINT/SIGTERM.
#include "replay_cli.hpp"

#include <CLI/CLI.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "mcap/data_crc.hpp"
#include "replay.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop.store(true); }
}  // namespace

int despin::ground::replay_main(int argc, char** argv) {
  CLI::App app{"despin-replay: republish a despin MCAP recording on its original DDS topics (Cyclone DDS)"};
  std::string file;
  despin::ground::ReplayOptions o;
  app.add_option("FILE", file, "MCAP recording")->required();
  app.add_option("--rate", o.rate, "pacing factor over the recorded log times (2 = twice as fast)")->check(CLI::Range(1e-6, 1e6));
  app.add_flag("--as-fast-as-possible", o.as_fast_as_possible, "ignore the recorded pacing");
  app.add_option("--topics", o.topics, "comma-separated topics (default: every despin topic in the file)");
  app.add_option("--start", o.start_s, "start this many seconds after the first message")->check(CLI::Range(0.0, 1e12));
  app.add_option("--end", o.end_s, "stop at this many seconds after the first message")->check(CLI::Range(0.0, 1e12));
  app.add_flag("--loop", o.loop, "repeat until interrupted");
  bool ignore_crc = false;
  app.add_flag("--ignore-crc", ignore_crc,
               "replay even if the data-section CRC does not match (forensics: corrupt samples may be published)");
  app.add_option("--security-dir", o.security_dir,
                 "DDS Security: a deploy/security/make-pki.sh directory (identity despin-replay, which may publish "
                 "only RotationMeasurement; docs/security.md)");
  app.add_option("--wait-readers", o.wait_for_readers, "wait for this many matched readers per topic first")->check(CLI::Range(0, 1000));
  app.add_option("--wait-timeout", o.wait_timeout_s, "give up waiting for readers after this [s]")->check(CLI::Range(0.0, 3600.0));
  bool live = false;
  app.add_option("--partition", o.partition,
                 "publish on this DDS partition (default despin-replay: no live service reads it)");
  app.add_flag("--live", live,
               "publish on the services' partition, as the recorded processes did; refused while a live run is on "
               "the domain");
  CLI11_PARSE(app, argc, argv);
  if (live) o.partition.clear();
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  o.stop = &g_stop;
  if (o.security_dir.empty())
    std::fprintf(stderr, "despin-replay: INSECURE: DDS Security is off (no --security-dir; development only)\n");
  try {
    const auto rec = despin::mcap::Reader::open(file);
    if (!ignore_crc) despin::mcap::require_data_crc(rec.bytes(), file);
    const auto r = despin::ground::replay(rec, o);
    std::string json = "{\"published\":" + std::to_string(r.published) + ",\"loops\":" + std::to_string(r.loops) +
                       ",\"skipped\":" + std::to_string(r.skipped_foreign) + ",\"topics\":{";
    bool first = true;
    for (const auto& [t, n] : r.per_topic) {
      json += (first ? "\"" : ",\"") + t + "\":" + std::to_string(n);
      first = false;
    }
    std::cout << json << "}}" << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "despin-replay: %s\n", e.what());
    return 1;
  }
}
