#include "process_group.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace despin::services {

namespace fs = std::filesystem;

std::string service_dir(const std::string& explicit_dir) {
  if (!explicit_dir.empty()) return explicit_dir;
  if (const char* env = std::getenv("DESPIN_SERVICE_DIR"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the despin binary's directory (/proc/self/exe): " + ec.message());
  return self.parent_path().string();
}

void require_service_binaries(const std::string& dir, const std::vector<std::string>& names) {
  for (const auto& name : names) {
    const fs::path bin = fs::path(dir) / name;
    if (access(bin.c_str(), X_OK) != 0) {
      throw std::runtime_error("service binary " + name + " not found or not executable: " + bin.string() +
                               " (build it, or set --service-dir / DESPIN_SERVICE_DIR)");
    }
  }
}

ProcessGroup::ProcessGroup(std::string dir, std::vector<std::string> names)
    : dir_(std::move(dir)), names_(std::move(names)) {
  require_service_binaries(dir_, names_);
}

void ProcessGroup::start(const std::vector<std::string>& args,
                         const std::map<std::string, std::vector<std::string>>& extra, const Launcher& launch,
                         const ServiceStartOrder& order) {
  const std::vector<std::string>& names = order.names.empty() ? names_ : order.names;
  for (const auto& name : names) {
    if (&name != &names.front() && order.gap.count() > 0) std::this_thread::sleep_for(order.gap);
    LaunchCommand c{(fs::path(dir_) / name).string(), args};
    if (const auto it = extra.find(name); it != extra.end()) c.args.insert(c.args.end(), it->second.begin(), it->second.end());
    if (launch) c = launch(name, c.path, c.args);
    children_.push_back(std::make_unique<ChildProcess>(name, c.path, c.args));
  }
}

void ProcessGroup::write_pid_file(const std::string& path) const {
  std::ofstream f(path, std::ios::trunc);
  for (const auto& c : children_) f << c->name() << ' ' << c->pid() << '\n';
  if (!f) throw std::runtime_error("cannot write the pid file " + path);
}

std::vector<std::string> ProcessGroup::take_ended() {
  std::vector<std::string> out;
  for (auto it = children_.begin(); it != children_.end();) {
    if ((*it)->running()) {
      ++it;
      continue;
    }
    out.push_back((*it)->name() + " (pid " + std::to_string((*it)->pid()) + ") " + (*it)->exit_description());
    it = children_.erase(it);
  }
  return out;
}

std::vector<std::string> ProcessGroup::stop(double stop_s, double terminate_s) {
  using Clock = std::chrono::steady_clock;
  const auto ms = [](double s) { return std::chrono::milliseconds(static_cast<int64_t>(s * 1000)); };
  const auto wait_all = [&](std::chrono::milliseconds t) {
    const auto until = Clock::now() + t;
    for (auto& c : children_) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now());
      c->wait_exit(std::max(left, std::chrono::milliseconds(0)));
    }
  };
  std::vector<std::string> unclean;
  wait_all(ms(stop_s));
  for (auto& c : children_) c->signal(SIGTERM);
  wait_all(ms(terminate_s));
  std::vector<const ChildProcess*> killed;
  for (auto& c : children_) {
    if (c->running()) {
      c->signal(SIGKILL);
      killed.push_back(c.get());
    }
  }
  wait_all(std::chrono::milliseconds(2000));
  for (auto& c : children_) {
    if (std::find(killed.begin(), killed.end(), c.get()) != killed.end()) {
      unclean.push_back(c->name() + " ignored STOP and SIGTERM; killed");
    } else if (!c->running() && !c->exited_cleanly()) {
      unclean.push_back(c->name() + " " + c->exit_description());
    }
  }
  children_.clear();  // reaps (SIGKILL for anything still there)
  return unclean;
}

}  // namespace despin::services
