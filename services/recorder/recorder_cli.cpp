// despin-recorder: records despin's DDS topics (Cyclone DDS) into MCAP files.
//   despin-recorder -o OUT.mcap [--topics A,B] [--compression zstd|none] [--split-size MB]
//                   [--split-duration S] [--duration S] ...
//   despin-recorder recover IN.mcap OUT.mcap
// Stops on SIGINT/SIGTERM (or after --duration) and prints one JSON line of counters.
#include "recorder_cli.hpp"

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <iostream>

#include "cyclone/ready_fd.hpp"
#include "mcap/recover.hpp"
#include "mcap/split_writer.hpp"
#include "recorder.hpp"
#include "security/identity_files.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }
}  // namespace

int despin::ground::recorder_main(int argc, char** argv) {
  CLI::App app{"despin-recorder: record despin DDS topics (Cyclone DDS) into MCAP"};
  app.require_subcommand(0, 1);
  std::string out = "run.mcap", topics, compression = "zstd";
  double split_mb = 0, split_s = 0, duration_s = 0, chunk_kb = 1024, flush_s = 0.5, queue_mb = 256;
  app.add_option("-o,--output", out, "output MCAP file (split parts: NAME_001.mcap, ...)");
  app.add_option("--topics", topics, "comma-separated topics (default: every despin topic)");
  app.add_option("--compression", compression, "chunk compression: zstd or none")->check(CLI::IsMember({"zstd", "none"}));
  app.add_option("--chunk-size", chunk_kb, "chunk size [kB] (uncompressed)")->check(CLI::Range(1.0, 1e6));
  app.add_option("--split-size", split_mb, "start a new file at this size [MB] (0: never)")->check(CLI::Range(0.0, 1e7));
  app.add_option("--split-duration", split_s, "start a new file after this log time [s] (0: never)")->check(CLI::Range(0.0, 1e9));
  app.add_option("--duration", duration_s, "stop after this wall time [s] (0: at SIGINT/SIGTERM)")->check(CLI::Range(0.0, 1e9));
  app.add_option("--flush-interval", flush_s, "close the open chunk and flush at least this often [s]")->check(CLI::Range(0.01, 3600.0));
  std::string security_dir;
  app.add_option("--security-dir", security_dir,
                 "DDS Security: a deploy/security/make-pki.sh directory (identity despin-recorder; docs/security.md)");
  app.add_option("--queue", queue_mb, "write queue bound [MB]; samples beyond it are dropped and counted")->check(CLI::Range(0.001, 1e5));

  bool no_derived = false;
  int ready_fd = -1;
  app.add_option("--ready-fd", ready_fd,
                 "write one line to this open descriptor once the participant and the readers are up, then close "
                 "it (an insecure despin run waits for it before it creates its own participant)")
      ->check(CLI::Range(0, 1 << 20));
  app.add_flag("--no-derived", no_derived, "do not write the derived Foxglove channels (/despin/tf, /despin/scene/*, /despin/log)");

  auto* rec = app.add_subcommand("recover", "rebuild a complete MCAP file from a truncated or damaged one");
  std::string in_path, out_path;
  rec->add_option("IN", in_path, "damaged MCAP file")->required();
  rec->add_option("OUT", out_path, "rebuilt MCAP file")->required();
  CLI11_PARSE(app, argc, argv);

  try {
    despin::mcap::WriterOptions wo;
    wo.compression = despin::mcap::parse_compression(compression);
    wo.chunk_size_bytes = static_cast<std::size_t>(chunk_kb * 1024);
    wo.library = "despin-recorder";
    if (rec->parsed()) {
      const auto r = despin::mcap::recover_file(in_path, out_path, wo);
      std::printf(
          "{\"input_bytes\":%llu,\"bytes_used\":%llu,\"chunks_kept\":%llu,\"chunks_dropped\":%llu,"
          "\"messages\":%llu,\"messages_orphaned\":%llu,\"data_crc\":\"%s\",\"unverified_records\":%llu,"
          "\"complete\":%s}\n",
          (unsigned long long)r.input_bytes, (unsigned long long)r.bytes_used, (unsigned long long)r.chunks_kept,
          (unsigned long long)r.chunks_dropped, (unsigned long long)r.messages, (unsigned long long)r.messages_orphaned,
          despin::mcap::to_string(r.data_crc), (unsigned long long)r.unverified_records,
          r.complete() ? "true" : "false");
      return 0;
    }
    despin::ground::check_ready_fd(ready_fd);
    // A bad identity stops the recorder before it creates any file.
    if (!security_dir.empty())
      despin::security::check_identity(despin::security::identity_files(security_dir, "despin-recorder"));
    else
      std::fprintf(stderr, "despin-recorder: INSECURE: DDS Security is off (no --security-dir; development only)\n");
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    despin::mcap::SplittingWriter sink(
        out, wo,
        despin::mcap::SplitOptions{static_cast<std::uint64_t>(split_mb * 1e6), static_cast<std::uint64_t>(split_s * 1e9)});
    despin::ground::RecorderOptions ro;
    ro.topics = topics;
    ro.security_dir = security_dir;
    ro.derived_channels = !no_derived;
    ro.flush_interval = std::chrono::milliseconds(static_cast<long>(flush_s * 1000));
    ro.max_queue_bytes = static_cast<std::size_t>(queue_mb * 1e6);
    despin::ground::Recorder recorder(sink, ro);
    std::fprintf(stderr, "despin-recorder: recording into %s\n", out.c_str());
    despin::ground::tell_ready(ready_fd);
    const auto t0 = std::chrono::steady_clock::now();
    auto next_beat = t0;
    while (!g_stop) {
      if (std::chrono::steady_clock::now() >= next_beat) {  // 4 Hz, like the services' heartbeat
        recorder.beat();
        next_beat = std::chrono::steady_clock::now() + std::chrono::milliseconds(250);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (duration_s > 0 && std::chrono::steady_clock::now() - t0 >= std::chrono::duration<double>(duration_s)) break;
    }
    recorder.stop();
    sink.close();
    std::string json = "{\"files\":[";
    for (std::size_t i = 0; i < sink.files().size(); ++i) json += (i ? ",\"" : "\"") + sink.files()[i] + "\"";
    json += "],\"topics\":{";
    bool first = true;
    std::uint64_t drops = 0;
    for (const auto& [t, c] : recorder.counters()) {
      json += (first ? "\"" : ",\"") + t + "\":{\"received\":" + std::to_string(c.received) +
              ",\"written\":" + std::to_string(c.written) + ",\"dropped\":" + std::to_string(c.dropped) + "}";
      first = false;
      drops += c.dropped;
    }
    json += "},\"dropped\":" + std::to_string(drops) + "}";
    std::cout << json << std::endl;
    if (drops) std::fprintf(stderr, "despin-recorder: %llu samples dropped (write queue full)\n", (unsigned long long)drops);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "despin-recorder: %s\n", e.what());
    return 1;
  }
}
