#include "console_process.hpp"

#include "counters_file.hpp"
#include "dds/loopback_guard.hpp"
#include "process_group.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <vector>

namespace despin::services {

namespace {
// Discovery at normal priority, the run below it: the console starts at nice 0 and puts all its
// threads (Cyclone's too) at nice 10 when the run starts (SIGUSR2, run_started). At nice 10 from the
// start, its discovery of the services' participants lagged their endpoint announcements on a
// loaded machine and Cyclone dropped those (1 run in 8 at load 6: a service's writer unmatched,
// its last samples unacknowledged, its stop 5 s late; docs/console.md, "The START
// acknowledgement").
constexpr int kConsoleStartNice = 0;
}  // namespace

ConsoleProcess::ConsoleProcess(const std::string& dir, int port, std::string counters_path)
    : path_((std::filesystem::path(dir) / "despin-console").string()), counters_path_(std::move(counters_path)), port_(port) {
  if (access(path_.c_str(), X_OK) != 0)
    throw std::runtime_error("despin-console not found or not executable: " + path_ + " (build it, or run without --console)");
}

ConsoleProcess::~ConsoleProcess() = default;

void ConsoleProcess::start(int domain_id, const std::string& security_dir) {
  ::setenv("DESPIN_DOMAIN_ID", std::to_string(domain_id).c_str(), 1);
  ready_ = std::make_unique<ReadyPipe>();
  stop_requested_ = false;
  // --below-run: its own threads SCHED_IDLE during the run (services/console/own_threads.hpp).
  std::vector<std::string> args{"--port", std::to_string(port_), "--below-run", "--ready-fd", std::to_string(ready_->child_end())};
  // The operator's command token beside the run's outputs (OUT/console.token, 0600; docs/console.md).
  if (!counters_path_.empty())
    args.insert(args.end(), {"--token-file", (std::filesystem::path(counters_path_).parent_path() / "console.token").string()});
  if (!security_dir.empty()) args.insert(args.end(), {"--security-dir", security_dir});
  ready_->hand_over([&] {
    child_ = std::make_unique<ChildProcess>("despin-console", path_, args, counters_path_, kConsoleStartNice, ready_->child_end());
  });
}

bool ConsoleProcess::wait_ready(double timeout_s, const std::function<bool()>& stop_requested) {
  return ready_->wait_for(*child_, timeout_s, stop_requested, [this] { return description(); });
}

bool ConsoleProcess::running() { return child_ && child_->running(); }

std::string ConsoleProcess::url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/"; }

std::string ConsoleProcess::description() const {
  return child_ ? "despin-console (pid " + std::to_string(child_->pid()) + ") " + child_->exit_description()
                : "despin-console (not started)";
}

void ConsoleProcess::run_started() {
  if (child_) child_->signal(SIGUSR2);
}

void ConsoleProcess::run_stopping() {
  if (child_) child_->signal(SIGUSR1);
}

void ConsoleProcess::request_stop() {
  if (!child_ || stop_requested_) return;
  child_->signal(SIGINT);
  stop_requested_ = true;
}

void ConsoleProcess::stop(double timeout_s) {
  if (!child_) return;
  request_stop();
  if (!child_->wait_exit(std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000)))) {
    std::cerr << "despin run: despin-console did not stop within " << timeout_s << " s; killing it" << std::endl;
    child_->signal(SIGKILL);
    child_->wait_exit(std::chrono::milliseconds(2000));
  }
  exited_cleanly_ = child_->exited_cleanly();
  if (!exited_cleanly_) std::cerr << "despin run: " << description() << std::endl;
  child_.reset();
}

nlohmann::json ConsoleProcess::report() const {
  nlohmann::json r{{"url", url()}, {"console_exited_cleanly", exited_cleanly_}};
  add_counters_from(r, counters_path_);
  return r;
}

void make_run_console(std::optional<ConsoleProcess>& out, const DistributedOptions& o) {
  if (!o.console) return;
  out.emplace(service_dir(o.service_dir), o.console_port, o.console_counters_path);
  if (o.security_dir.empty()) out->start(o.domain_id >= 0 ? o.domain_id : dds::domain_id_from_env());
}

}  // namespace despin::services
