#include "recorder_process.hpp"

#include "counters_file.hpp"
#include "mcap/recover.hpp"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <vector>

namespace despin::services {

RecorderProcess::RecorderProcess(const std::string& dir, std::string record_path)
    : path_((std::filesystem::path(dir) / "despin-recorder").string()), record_path_(std::move(record_path)),
      files_{record_path_} {
  if (access(path_.c_str(), X_OK) != 0) {
    throw std::runtime_error("despin-recorder not found or not executable: " + path_ + " (build it, or run with --no-record)");
  }
}

void RecorderProcess::start(int domain_id, const std::string& security_dir, bool with_ready) {
  ::setenv("DESPIN_DOMAIN_ID", std::to_string(domain_id).c_str(), 1);
  std::vector<std::string> args{"-o", record_path_};
  if (!security_dir.empty()) args.insert(args.end(), {"--security-dir", security_dir});
  ready_.reset();
  if (with_ready) {
    ready_ = std::make_unique<ReadyPipe>();
    args.insert(args.end(), {"--ready-fd", std::to_string(ready_->child_end())});
  }
  LaunchCommand c{path_, args};
  if (launch_) c = launch_("despin-recorder", c.path, c.args);
  const auto launch = [&] {
    child_ = std::make_unique<ChildProcess>("despin-recorder", c.path, c.args, record_path_ + ".counters.json", -1,
                                            ready_ ? ready_->child_end() : -1);
  };
  if (ready_)
    ready_->hand_over(launch);
  else
    launch();
}

bool RecorderProcess::wait_ready(double timeout_s, const std::function<bool()>& stop_requested) {
  if (!ready_) throw std::logic_error("RecorderProcess::wait_ready without start(..., with_ready)");
  return ready_->wait_for(*child_, timeout_s, stop_requested, [this] { return description(); });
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

std::string RecorderProcess::restart(int domain_id, const std::string& security_dir) {
  if (child_) child_->wait_exit(std::chrono::milliseconds(0));
  child_.reset();
  cut_.push_back(record_path_);
  std::filesystem::path next(files_.front());
  next.replace_extension();
  record_path_ = next.string() + "." + std::to_string(files_.size() + 1) + ".mcap";  // run.2.mcap
  files_.push_back(record_path_);
  start(domain_id, security_dir);
  return record_path_;
}

void RecorderProcess::recover_cut_files() {
  for (const std::string& f : cut_) {
    std::filesystem::remove(f + ".counters.json");  // empty: the killed recorder never wrote its counters
    const std::string tmp = f + ".recovering";
    try {
      const mcap::RecoverReport r = mcap::recover_file(f, tmp);
      std::filesystem::rename(tmp, f);
      std::cerr << "despin run: " << f << " (cut when its recorder died) recovered in place: " << r.messages
                << " messages kept" << (r.chunks_dropped ? ", " + std::to_string(r.chunks_dropped) + " damaged chunks dropped" : "")
                << std::endl;
    } catch (const std::exception& e) {
      std::filesystem::remove(tmp);
      std::cerr << "despin run: " << f << " (cut when its recorder died) could not be recovered: " << e.what()
                << " (despin-recorder recover)" << std::endl;
    }
  }
  cut_.clear();
}

nlohmann::json RecorderProcess::report() const {
  nlohmann::json r{{"path", record_path_}, {"recorder_exited_cleanly", exited_cleanly_}};
  add_counters_from(r, record_path_ + ".counters.json");
  if (files_.size() > 1) {
    r["restarts"] = files_.size() - 1;
    for (const std::string& f : files_) {
      nlohmann::json one{{"path", f}};
      add_counters_from(one, f + ".counters.json");
      r["files"].push_back(one);
    }
  }
  return r;
}

}  // namespace despin::services
