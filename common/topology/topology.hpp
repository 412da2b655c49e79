// The topology of the distributed twin (deploy/topology/despin.topology; schema
// topology.proto): processes × topics × QoS profile × publisher/subscriber, parsed once from
// the copy embedded at build time and checked (names unique, every endpoint's topic and every
// topic's profile declared, topic names of [A-Za-z0-9_]). Everything that needs the wiring
// asks here instead of keeping its own table.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "topology/topology.pb.h"

namespace despin::topology {

// The project's topology; throws std::runtime_error naming the problem if the embedded file
// is malformed (a build-time fault: the topology unit test catches it first).
const Topology& despin_topology();
// Parses and checks a topology text (for tests and tools); `origin` names it in errors.
Topology parse_topology(std::string_view text, const std::string& origin);

const Topic& topic(std::string_view type);            // by IDL type; throws listing the known ones
const Topic* find_topic_by_name(std::string_view name);  // by DDS topic name; nullptr if none
const Process& process(std::string_view name);        // throws listing the known ones
const Profile& profile(std::string_view name);

bool publishes(const Process& p, std::string_view type);
bool subscribes(const Process& p, std::string_view type);

// Which optional processes a run has.
struct RunSet {
  bool closed_loop = false;  // scenario resync policy is not none: despin-plant runs
  bool recording = false;    // despin-recorder runs
  bool console = false;      // despin-console takes part (despin run --console / --console-attached)
};
bool in_run(const Process& p, const RunSet& run);  // the supervisor itself included
// The processes the supervisor starts for a run, in file order (services first, then the
// recorder is the caller's: it is started before the others).
std::vector<const Process*> services_to_launch(const RunSet& run);
// The processes of the run that publish / subscribe a type (wildcards count).
std::vector<const Process*> writers_of(std::string_view type, const RunSet& run);
std::vector<const Process*> readers_of(std::string_view type, const RunSet& run);
// "despin-jitter, despin-optimiser": for messages.
std::string names(const std::vector<const Process*>& ps);

}  // namespace despin::topology
