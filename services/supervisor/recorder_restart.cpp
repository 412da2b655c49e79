#include "recorder_restart.hpp"

#include <iostream>
#include <stdexcept>

namespace despin::services {

void replace_dead_recorder(RecorderProcess& recorder, RunMonitor& monitor, int domain_id,
                           const std::string& security_dir, bool lockstep, double timeout_s) {
  const std::string what = recorder.description();
  if (lockstep) monitor.command(despin::RUN_PAUSE);
  // The dead recorder's readers stay matched until its lease ends: the new ones are told apart.
  const RunMonitor::LatchedMatches before = monitor.latched_matches();
  recorder.restart(domain_id, security_dir);
  std::cerr << "despin run: " << what << " during the run at seq " << monitor.last_seq() << "; recording goes on in "
            << recorder.files().back() << (lockstep ? " (the run paused until it has joined)" : "") << std::endl;
  if (!monitor.wait_for_new_recorder(before, std::chrono::milliseconds(static_cast<int64_t>(timeout_s * 1000))))
    throw std::runtime_error("the restarted despin-recorder did not subscribe within " + std::to_string(static_cast<int>(timeout_s)) + " s");
  if (lockstep) monitor.command(despin::RUN_RESUME);
}

}  // namespace despin::services
