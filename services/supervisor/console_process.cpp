#include "console_process.hpp"

#include "counters_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

namespace despin::services {

namespace {
constexpr int kConsoleNice = 10;
}  // namespace

ConsoleProcess::ConsoleProcess(const std::string& dir, int port, std::string counters_path)
    : path_((std::filesystem::path(dir) / "despin-console").string()), counters_path_(std::move(counters_path)), port_(port) {
  if (access(path_.c_str(), X_OK) != 0)
    throw std::runtime_error("despin-console not found or not executable: " + path_ + " (build it, or run without --console)");
}

void ConsoleProcess::start(int domain_id, const std::string& security_dir) {
  ::setenv("DESPIN_DOMAIN_ID", std::to_string(domain_id).c_str(), 1);
  // --below-run: its own threads SCHED_IDLE during the run (services/console/own_threads.hpp).
  std::vector<std::string> args{"--port", std::to_string(port_), "--below-run"};
  // The operator's command token beside the run's outputs (OUT/console.token, 0600; docs/console.md).
  if (!counters_path_.empty())
    args.insert(args.end(), {"--token-file", (std::filesystem::path(counters_path_).parent_path() / "console.token").string()});
  if (!security_dir.empty()) args.insert(args.end(), {"--security-dir", security_dir});
  // Below the run: the pulse cycle's processes come first on a shared machine, the console
  // takes what CPU they leave (its readers are deep; docs/console.md, "Performance").
  child_ = std::make_unique<ChildProcess>("despin-console", path_, args, counters_path_, kConsoleNice);
}

bool ConsoleProcess::running() { return child_ && child_->running(); }

std::string ConsoleProcess::url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/"; }

std::string ConsoleProcess::description() const {
  return child_ ? "despin-console (pid " + std::to_string(child_->pid()) + ") " + child_->exit_description()
                : "despin-console (not started)";
}

void ConsoleProcess::run_stopping() {
  if (child_) child_->signal(SIGUSR1);
}

void ConsoleProcess::stop(double timeout_s) {
  if (!child_) return;
  child_->signal(SIGINT);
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

}  // namespace despin::services
