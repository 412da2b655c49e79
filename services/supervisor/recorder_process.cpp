#include "recorder_process.hpp"

#include "counters_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

namespace despin::services {

RecorderProcess::RecorderProcess(const std::string& dir, std::string record_path)
    : path_((std::filesystem::path(dir) / "despin-recorder").string()), record_path_(std::move(record_path)) {
  if (access(path_.c_str(), X_OK) != 0) {
    throw std::runtime_error("despin-recorder not found or not executable: " + path_ + " (build it, or run with --no-record)");
  }
}

void RecorderProcess::start(int domain_id, const std::string& security_dir) {
  ::setenv("DESPIN_DOMAIN_ID", std::to_string(domain_id).c_str(), 1);
  std::vector<std::string> args{"-o", record_path_};
  if (!security_dir.empty()) args.insert(args.end(), {"--security-dir", security_dir});
  LaunchCommand c{path_, args};
  if (launch_) c = launch_("despin-recorder", c.path, c.args);
  child_ = std::make_unique<ChildProcess>("despin-recorder", c.path, c.args, record_path_ + ".counters.json");
}

bool RecorderProcess::running() { return child_ && child_->running(); }

std::string RecorderProcess::description() const {
  return child_ ? "despin-recorder (pid " + std::to_string(child_->pid()) + ") " + child_->exit_description()
                : "despin-recorder (not started)";
}

void RecorderProcess::stop(double timeout_s) {
  if (!child_) return;
  child_->signal(SIGINT);
  if (!child_->wait_exit(std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000)))) {
    std::cerr << "despin run: despin-recorder did not stop within " << timeout_s
              << " s; killing it (run 'despin-recorder recover' on the file)" << std::endl;
    child_->signal(SIGKILL);
    child_->wait_exit(std::chrono::milliseconds(2000));
  }
  exited_cleanly_ = child_->exited_cleanly();
  if (!exited_cleanly_) std::cerr << "despin run: " << description() << std::endl;
  child_.reset();
}

nlohmann::json RecorderProcess::report() const {
  nlohmann::json r{{"path", record_path_}, {"recorder_exited_cleanly", exited_cleanly_}};
  add_counters_from(r, record_path_ + ".counters.json");
  return r;
}

}  // namespace despin::services
