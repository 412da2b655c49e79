// despin-console: the ground station's live feed (docs/console.md).
//   despin-console [--address 127.0.0.1] [--port 8765] [--topics A,B] [--page-dir DIR]
//                  [--mcap FILE [--rate R] [--paused]] [--history S] [--history-mb MB] [--security-dir DIR] [--duration S]
//                  [--token-file FILE] [--allow-remote] [--take-interval MS] [--below-run] [--ready-fd FD]
// Stops on SIGINT/SIGTERM (or after --duration) and prints one JSON line of counters.
#include "console_cli.hpp"

#include <CLI/CLI.hpp>
#include <utility>
#include <boost/asio/ip/address.hpp>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <ctime>
#include <iostream>

#include "console.hpp"
#include "cyclone/ready_fd.hpp"
#include "own_threads.hpp"
#include "paths/share_dir.hpp"
#include "security/identity_files.hpp"

namespace despin::console {
namespace {

// The page's folders: the page itself at "/", its npm packages at "/npm/".
std::vector<Mount> page_mounts(const std::string& dir) {
  return {{"/", dir}, {"/npm/", std::filesystem::path(dir) / "node_modules"}};
}

// $XDG_RUNTIME_DIR (a per-user 0700 folder) when there is one, else the home folder.
std::string default_token_file() {
  if (const char* x = std::getenv("XDG_RUNTIME_DIR"); x && *x) return std::string(x) + "/despin-console.token";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.despin-console.token";
  return "despin-console.token";
}

std::string counters_json(const Console& c) {
  nlohmann::json topics = nlohmann::json::object();
  for (const auto& t : c.counters())
    topics[t.topic] = {{"received", t.received}, {"writers", t.writers}, {"advertised", t.advertised}};
  const ServerStats s = c.server_stats();
  nlohmann::json j{{"topics", topics},
                   {"clients", s.clients},
                   {"frames_sent", s.frames_sent},
                   {"dropped", s.dropped},
                   {"http_requests", s.http_requests},
                   {"derived_published", c.derived_published()}};
  if (const auto k = c.command_counters())
    j["commands"] = {{"accepted", k->accepted}, {"refused", k->refused}, {"unauthorized", k->unauthorized},
                     {"malformed", k->malformed}};
  if (const auto a = c.alarm_counters())
    j["alarms"] = {{"published", a->published}, {"acknowledged", a->acknowledged}, {"refused", a->refused},
                   {"unauthorized", a->unauthorized}, {"malformed", a->malformed}};
  return j.dump();
}

}  // namespace

namespace {
// --below-run, from the run's START: the console's nice value below the run's processes.
constexpr int kBelowRunNice = 10;

// SIGUSR1 (`despin run --console` sends it with its RunControl STOP): the run's processes are
// stopping, each after its readers (this console's among them) acknowledged its last samples.
// Once every writer of theirs has left, everything they wrote is in this console's readers
// (docs/console-performance-log.md, "What the stop is made of"), so it stops then, while they
// are still tearing down, instead of after they have exited; and once their participants have
// left too (console.hpp: a writer whose announcement Cyclone dropped is known only by its
// participant until Fast DDS repeats it). SIGINT or SIGTERM meanwhile stops it at once.
void wait_for_the_run_to_leave(Console& console, const sigset_t& stop_set) {
  const timespec tick{0, 5'000'000};
  while (console.run_writers() > 0 || !console.run_participants().empty()) {
    const int sig = sigtimedwait(&stop_set, nullptr, &tick);
    if (sig == SIGINT || sig == SIGTERM) return;
  }
}
}  // namespace

int console_main(int argc, char** argv) {
  CLI::App app{"despin-console: live Foxglove WebSocket feed and operator page of despin's DDS topics (Cyclone DDS)"};
  ConsoleOptions o;
  int port = 8765;
  double duration_s = 0;
  bool allow_remote = false;
  std::string page_dir = paths::share_dir().empty() ? "" : paths::share_dir() + "/console";
  app.add_option("--address", o.server.address, "address to listen on (loopback unless --allow-remote)");
  app.add_option("--port", port, "TCP port of the page and the WebSocket (0: any free port)")->check(CLI::Range(0, 65535));
  app.add_option("--topics", o.topics, "comma-separated topics (default: every despin topic)");
  app.add_option("--page-dir", page_dir, "folder of the operator page (default share/despin/console)");
  app.add_option("--security-dir", o.security_dir,
                 "DDS Security: a deploy/security/make-pki.sh directory (identity despin-console; docs/security.md)");
  app.add_option("--duration", duration_s, "stop after this wall time [s] (0: at SIGINT/SIGTERM)")->check(CLI::Range(0.0, 1e9));
  double history_s = 600, history_mb = 256;
  app.add_option("--history", history_s, "ring buffer: a late subscriber first gets this many seconds [s] (0: off)")
      ->check(CLI::Range(0.0, 86400.0));
  app.add_option("--history-mb", history_mb, "ring buffer bound over all topics [MB]")->check(CLI::Range(0.0, 1e5));
  int take_ms = static_cast<int>(o.take_interval.count());
  app.add_option("--take-interval", take_ms,
                 "live: take the DDS samples in batches at most every this many ms (0: each at once; default 20)")
      ->check(CLI::Range(0, 1000));
  app.add_option("--mcap", o.mcap_path, "serve this recording (despin-recorder MCAP) instead of the live domain");
  app.add_option("--rate", o.mcap_rate, "--mcap: playback speed over the recorded pacing (0: as fast as possible)")
      ->check(CLI::Range(0.0, 1e6));
  app.add_flag("--paused", o.mcap_paused, "--mcap: start paused (play, pause, seek and rate from the page or Foxglove's parameters)");
  std::string token_file = default_token_file();
  app.add_option("--token-file", token_file,
                 "the operator's command token: made (0600) when missing, refused when others may read it")
      ->default_str(token_file);
  app.add_flag("--allow-remote", allow_remote, "allow an --address outside 127.0.0.0/8 (operators on another host)");
  bool below_run = false;
  app.add_flag("--below-run", below_run,
               "live: the console's own threads run SCHED_IDLE until it stops (Cyclone's keep normal "
               "scheduling), and at SIGUSR2 (the run started) every thread goes to nice 10: a run's "
               "process never waits for them (despin run --console sets it)");
  int ready_fd = -1;
  app.add_option("--ready-fd", ready_fd,
                 "write one line to this open descriptor once the participant, the readers and the page are up, "
                 "then close it (despin run --console waits for it)")
      ->check(CLI::Range(0, 1 << 20));
  CLI11_PARSE(app, argc, argv);

  try {
    boost::system::error_code ec;
    const auto addr = boost::asio::ip::make_address(o.server.address, ec);
    if (ec) throw std::invalid_argument("--address \"" + o.server.address + "\" is not an IP address");
    if (!addr.is_loopback() && !allow_remote)
      throw std::invalid_argument("--address " + o.server.address +
                                  " is not a loopback address (127.0.0.0/8, ::1); --allow-remote permits it");
    ground::check_ready_fd(ready_fd);
    o.server.port = static_cast<std::uint16_t>(port);
    o.take_interval = std::chrono::milliseconds(take_ms);
    o.server.history_age = std::chrono::seconds(static_cast<long>(history_s));
    o.server.history_max_bytes = static_cast<std::size_t>(history_mb * 1e6);
    o.server.mounts = page_mounts(page_dir);
    if (!o.security_dir.empty())
      security::check_identity(security::identity_files(o.security_dir, "despin-console"));
    else if (o.mcap_path.empty())
      std::fprintf(stderr, "despin-console: INSECURE: DDS Security is off (no --security-dir; development only)\n");
    if (o.mcap_path.empty()) {
      o.token = CommandToken::open_or_create(token_file);
      std::fprintf(stderr, "despin-console: command token in %s (%s, mode 0600; POST /api/command with "
                   "Authorization: Bearer <token>)\n", token_file.c_str(), o.token->created() ? "made now" : "read");
    }
    // SIGINT/SIGTERM (stop now), SIGUSR1 (the run is stopping: stop once its processes'
    // writers have left) and SIGUSR2 (the run started) blocked before any thread exists; the
    // main loop takes them with sigtimedwait.
    sigset_t stop_set;
    sigemptyset(&stop_set);
    sigaddset(&stop_set, SIGINT);
    sigaddset(&stop_set, SIGTERM);
    sigaddset(&stop_set, SIGUSR1);
    sigaddset(&stop_set, SIGUSR2);  // the run started (--below-run: below it from now on)
    pthread_sigmask(SIG_BLOCK, &stop_set, nullptr);

    Console console(o);
    std::fprintf(stderr, "despin-console: operator page http://%s:%u/ , Foxglove WebSocket ws://%s:%u/\n",
                 o.server.address.c_str(), console.port(), o.server.address.c_str(), console.port());
    if (below_run && o.mcap_path.empty()) set_own_threads_idle(true);
    ground::tell_ready(ready_fd);
    const auto t0 = std::chrono::steady_clock::now();
    const timespec tick{0, 200'000'000};
    int sig = -1;
    for (;;) {
      sig = sigtimedwait(&stop_set, nullptr, &tick);
      if (sig == SIGUSR2) {
        if (below_run && o.mcap_path.empty()) set_all_threads_nice(kBelowRunNice);
        continue;
      }
      if (sig >= 0) break;
      console.poll();
      if (duration_s > 0 && std::chrono::steady_clock::now() - t0 >= std::chrono::duration<double>(duration_s)) break;
    }
    // Stopping is the console's last work for the run: at its normal priority, so that a busy
    // machine cannot hold its final take and exit past the supervisor's stop timeout.
    if (below_run && o.mcap_path.empty()) set_own_threads_idle(false);
    if (sig == SIGUSR1) wait_for_the_run_to_leave(console, stop_set);
    console.stop();
    std::cout << counters_json(console) << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "despin-console: %s\n", e.what());
    return 1;
  }
}

}  // namespace despin::console
