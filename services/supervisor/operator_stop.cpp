#include "operator_stop.hpp"

#include <iostream>

namespace despin::services {

bool end_at_operator_stop(RunMonitor& monitor) {
  if (!monitor.operator_state().stopped) return false;
  // The records end at the last state (docs/console.md).
  std::cerr << "despin run: stopped by the operator (despin-console) at seq " << monitor.last_seq() << std::endl;
  monitor.end_at_last_state();
  return true;
}

bool exit_from_operator_stop(RunMonitor& monitor) {
  return monitor.operator_stopped_within(std::chrono::seconds(1));
}

void complete_unless_stopped(RunMonitor& monitor, const RunRecording& recording) {
  if (!monitor.operator_state().stopped && !monitor.complete()) monitor.complete_from_recording(recording.files());
}

}  // namespace despin::services
