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
#include <vector>

namespace despin::console {

class RunParticipants {
 public:
  // A reader of DCPSParticipant on `participant` (owned by it, deleted with it).
  explicit RunParticipants(dds_entity_t participant);
  // Alive participants whose entity name is a topology process other than `despin` and
  // `despin-console` (the services, the plant, the recorder), by name, sorted.
  std::vector<std::string> alive() const;

 private:
  dds_entity_t reader_;
};

}  // namespace despin::console
