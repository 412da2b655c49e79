// The run's other processes as DDS participants: despin-console's view of who is still on the
// domain (Cyclone's DCPSParticipant built-in topic), by the participant's entity name, which
// every despin process sets to its topology name.
//
// Why the console needs it besides the writers it has matched: a Cyclone participant drops a
// Fast DDS participant's first endpoint announcements when they overtake that participant's
// own announcement (Cyclone has not processed it yet), and Fast DDS 2.9 repeats them only at
// its discovery heartbeat, a second later. Until then the console does not know that writer
// at all, so "every writer has left" is true too early: the console left at the run's STOP
// while the service still waited for it to acknowledge its last samples (5 s, seen in 1 of 8
// 60-pulse runs at load 6; docs/console.md, "The START acknowledgement"). Waiting also for the
// participants keeps the console until the repeat has come and the service has its
// acknowledgements.
#pragma once

#include <dds/dds.h>

#include <string>
#include <string_view>
#include <vector>

namespace despin::console {

// A topology process of the run other than the supervisor (`despin`) and the console itself:
// the services, the plant, the recorder. The console stops once these have left, and counts
// the topics they publish as the run's output.
bool is_run_process(std::string_view name);

class RunParticipants {
 public:
  // A reader of DCPSParticipant on `participant` (owned by it, deleted with it).
  explicit RunParticipants(dds_entity_t participant);
  // Alive participants whose entity name is_run_process, by name, sorted.
  std::vector<std::string> alive() const;

 private:
  dds_entity_t reader_;
};

}  // namespace despin::console
