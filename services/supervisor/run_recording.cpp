#include "run_recording.hpp"

#include <iostream>
#include <sstream>
#include <stdexcept>

namespace despin::services {

namespace {
std::string fmt_s(double s) {
  std::ostringstream o;
  o << s << " s";
  return o.str();
}
}  // namespace

RunRecording::RunRecording(const std::string& dir, const std::string& record_path, const std::string& security_dir,
                           double discovery_s, double stop_s, Launcher launch)
    : security_dir_(security_dir), discovery_s_(discovery_s), stop_s_(stop_s) {
  if (record_path.empty()) return;
  recorder_.emplace(dir, record_path);
  recorder_->set_launcher(std::move(launch));
}

const std::vector<std::string>& RunRecording::files() const {
  static const std::vector<std::string> none;
  return recorder_ ? recorder_->files() : none;
}

void RunRecording::launch(int domain_id, bool with_ready) {
  recorder_->start(domain_id, security_dir_, with_ready);
  started_ = true;
  started_at_ = std::chrono::steady_clock::now();
  ++attempts_;
}

void RunRecording::spawn(int domain_id) {
  if (!recorder_) return;
  launch(domain_id, true);
  spawned_unwaited_ = true;
}

bool RunRecording::wait_spawned(const std::function<bool()>& stop_requested) {
  return !recorder_ || recorder_->wait_ready(discovery_s_, stop_requested);
}

void RunRecording::start(RunMonitor& monitor, int domain_id) {
  if (!recorder_) return;
  if (!spawned_unwaited_) launch(domain_id, false);  // else: spawned early, before our participant
  spawned_unwaited_ = false;
  // The recorder listens before the scenario is announced and the run starts.
  if (!monitor.wait_for_recorder(std::chrono::milliseconds(static_cast<int64_t>(discovery_s_ * 1000)))) {
    throw std::runtime_error("despin-recorder did not subscribe within " + fmt_s(discovery_s_) +
                             (recorder_->running() ? "" : " (" + recorder_->description() + ")"));
  }
}

// Should a secure pair still stay unmatched (the lost final handshake message of
// docs/security.md, fixed; not seen since): before START nothing is lost by a new recorder.
void RunRecording::restart_if_stuck(RunMonitor& monitor, int domain_id, const std::string& waiting) {
  if (waiting.empty() || !joins_last() || attempts_ >= kStartAttempts ||
      std::chrono::steady_clock::now() - started_at_ <= std::chrono::seconds(10))
    return;
  std::cerr << "despin run: secure services not ready 10 s after despin-recorder joined (" << waiting
            << "); restarting the recorder (attempt " << attempts_ + 1 << " of " << kStartAttempts
            << ", docs/security.md)" << std::endl;
  recorder_->stop(stop_s_);
  start(monitor, domain_id);
}

void RunRecording::check(RunMonitor& monitor, int domain_id, bool run_started, bool lockstep) {
  if (!recorder_ || !started_ || recorder_->running()) return;
  if (!run_started || recorder_->files().size() > kRecorderRestarts)
    throw std::runtime_error(recorder_->description() + "; the services were stopped");
  replace_dead(monitor, domain_id, lockstep);
}

void RunRecording::replace_dead(RunMonitor& monitor, int domain_id, bool lockstep) {
  const std::string what = recorder_->description();
  if (lockstep) monitor.command(despin::RUN_PAUSE);
  // The dead recorder's readers stay matched until its lease ends: the new ones are told apart.
  const RunMonitor::LatchedMatches before = monitor.latched_matches();
  recorder_->restart(domain_id, security_dir_);
  std::cerr << "despin run: " << what << " during the run at seq " << monitor.last_seq() << "; recording goes on in "
            << recorder_->files().back() << (lockstep ? " (the run paused until it has joined)" : "") << std::endl;
  if (!monitor.wait_for_new_recorder(before, std::chrono::milliseconds(static_cast<int64_t>(discovery_s_ * 1000))))
    throw std::runtime_error("the restarted despin-recorder did not subscribe within " +
                             std::to_string(static_cast<int>(discovery_s_)) + " s");
  if (lockstep) monitor.command(despin::RUN_RESUME);
}

void RunRecording::stop() {
  if (!recorder_) return;
  recorder_->stop(stop_s_);
  recorder_->recover_cut_files();
}

}  // namespace despin::services
