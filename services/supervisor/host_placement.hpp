// Where each process of a distributed run runs (docs/hil.md). The topology gives every process
// a host ("onboard", "ground"); a rig file (`despin run --hosts FILE`, made by
// deploy/hosts/netns-hosts.sh) says what each host is: a network namespace of this machine,
// its address, and its Fast DDS and Cyclone DDS profiles; `--place PROCESS=HOST` moves a
// process to another host for one run. Without a rig file every host is this machine's own
// namespace and nothing changes (the loopback profiles).
//
// Rig file, one host a line ('#' comments):
//   host NAME netns=NS address=A fastdds=PROFILE cyclonedds=PROFILE
#pragma once

#include <map>
#include <string>
#include <vector>

#include "launch_command.hpp"

namespace despin::services {

struct RigHost {
  std::string name;                // a host of the topology: "onboard", "ground"
  std::string netns;               // ip netns name (/run/netns/NS)
  std::string address;             // its IPv4 address on the rig link
  std::string fastdds_profile;     // the Fast DDS profile file of its onboard-vendor processes
  std::string cyclonedds_profile;  // the Cyclone DDS profile file of its ground-vendor processes
};

class HostPlacement {
 public:
  HostPlacement() = default;  // no rig: every process here, as launched
  // Reads the rig file and the `--place PROCESS=HOST` overrides; throws naming the file, line
  // and field, or the override, when a host is unknown, a field is missing or a process is
  // not in the topology.
  HostPlacement(const std::string& rig_file, const std::vector<std::string>& place);

  bool active() const { return !hosts_.empty(); }
  const std::string& host_of(const std::string& process) const;  // topology host or --place
  const RigHost& host(const std::string& process) const;         // only when active()

  // `path args` as started on the process's host: `ip netns exec NS [env CYCLONEDDS_URI=...]
  // path args`, with the host's Fast DDS profile and --dds-allow-lan for Fast DDS services.
  // Unchanged when there is no rig.
  LaunchCommand launch(const std::string& process, const std::string& path, std::vector<std::string> args) const;

  // Moves the calling process (the supervisor, before any DDS thread exists) into the network
  // namespace of `process`'s host; throws with the reason when it cannot.
  void enter(const std::string& process) const;

  // "despin-tracer@ground (despin-1234-ground)" lines for the run's log.
  std::string describe(const std::vector<std::string>& processes) const;

 private:
  std::map<std::string, RigHost> hosts_;
  std::map<std::string, std::string> place_;  // overrides: process -> host
  std::string ip_;                            // the ip binary
};

// How the run's children are started: on their host of the rig, if any (keeps references to
// both). The recorder is off the pulse path (zstd, disk): inheriting the supervisor's
// SCHED_FIFO (rt_priority > 0) it held a core at the services' priority for milliseconds and
// the twin missed its slot (docs/hil.md, 100 Hz), so it runs with normal scheduling.
Launcher run_launcher(const HostPlacement& hosts, int rt_priority);

}  // namespace despin::services
