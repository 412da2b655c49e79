// RunMonitor's side of the services' heartbeats (ServiceStatus): taking them, the final
// counters at stop, who is not ready yet, who fell silent, and the figures for summary.json.
#include "run_monitor.hpp"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <thread>

#include "wire/sample_checks.hpp"

namespace despin::services {

namespace {
using Clock = std::chrono::steady_clock;
}  // namespace

void RunMonitor::take_status() {
  const auto check = [&](const despin::ServiceStatus& s) -> Rejection {
    return !s.target_id().empty() && s.target_id() != target_id_ ? Rejection("") : std::nullopt;  // another run's
  };
  while (auto s = take_valid(status_in_, rejected_, check)) {
    Heard& h = heard_[s->service_name()];
    const auto now = Clock::now();
    if (h.silent) {
      std::cerr << "despin run: " << s->service_name() << " heard again after " << std::fixed << std::setprecision(1)
                << std::chrono::duration<double>(now - h.last).count() << std::defaultfloat << " s (" << s->detail() << ") at seq "
                << last_seq_ << std::endl;
      h.silent = false;
    }
    h.last = now;
    status_[s->service_name()] = *s;
  }
}

void RunMonitor::take_final_status(const std::vector<std::string>& names, std::chrono::milliseconds timeout) {
  const auto until = Clock::now() + timeout;
  const auto final_seen = [&](const std::string& name) {
    const auto it = status_.find(name);
    return it != status_.end() &&
           (it->second.state() == despin::SERVICE_STOPPING || it->second.state() == despin::SERVICE_FAILED);
  };
  for (;;) {
    take_status();
    if (std::all_of(names.begin(), names.end(), final_seen) || Clock::now() >= until) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::string RunMonitor::not_ready(const std::vector<std::string>& names) const {
  std::string waiting;
  for (const auto& name : names) {
    auto it = status_.find(name);
    const bool ready = it != status_.end() && it->second.state() != despin::SERVICE_STARTING &&
                       it->second.state() != despin::SERVICE_FAILED;
    if (!ready) {
      waiting += (waiting.empty() ? "" : "; ") + name +
                 (it == status_.end() ? std::string(" (no heartbeat)") : " (" + it->second.detail() + ")");
    }
  }
  if (!waiting.empty()) return waiting;
  // A writer of the topic's publisher in the topology, by name: on a plain domain another
  // participant's writer (an injector's) would otherwise count, and this volatile reader could
  // match the real one after its first sample (docs/security.md).
  const auto unmatched = [](const char* type, const std::vector<std::string>& have) {
    for (const std::string& p : topology_publishers(type))
      if (std::find(have.begin(), have.end(), p) != have.end()) return std::string();
    return std::string(type) + " writer";
  };
  for (const std::string& m : {unmatched("TwinState", state_in_.matched_writer_names()),
                               unmatched("PointingDisturbance", disturbance_in_.matched_writer_names()),
                               unmatched("AimCommand", aim_in_.matched_writer_names()),
                               unmatched("PulseResult", pulse_in_.matched_writer_names()),
                               truth_in_ ? unmatched("PlantTruth", truth_in_->matched_writer_names()) : ""}) {
    if (!m.empty()) return "supervisor reader without a " + m;
  }
  return {};
}

void RunMonitor::watch_heartbeats(const std::vector<std::string>& names, double silent_s, double own_stall_s) {
  const auto now = Clock::now();
  const bool restart_clocks = own_stall_s > silent_s / 2;
  if (restart_clocks)
    std::cerr << "despin run: own loop stalled for " << std::setprecision(3) << own_stall_s << std::setprecision(6)
              << " s (frozen or starved) at seq " << last_seq_ << "; heartbeats are judged from now" << std::endl;
  for (const auto& name : names) {
    Heard& h = heard_[name];
    if (restart_clocks || h.last == Clock::time_point{}) h.last = now;
    const double quiet = std::chrono::duration<double>(now - h.last).count();
    if (!h.silent && quiet > silent_s) {
      h.silent = true;
      std::cerr << "despin run: " << name << " silent (no heartbeat for " << silent_s << " s) at seq " << last_seq_
                << ": frozen, starved or cut off" << std::endl;
    }
  }
}

void RunMonitor::add_service_figures(RunFigures& f) const {
  for (const auto& [name, s] : status_) {
    f.services[name] = {s.samples_in(), s.samples_out(), s.deadline_misses(), s.liveliness_lost()};
    for (size_t i = 0; i < s.rejected_reasons().size() && i < s.rejected_counts().size(); ++i)
      f.rejected[name][s.rejected_reasons()[i]] = s.rejected_counts()[i];
  }
  if (rejected_.total() > 0) f.rejected["despin"] = rejected_.counts();
}

}  // namespace despin::services
