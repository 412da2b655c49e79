// How a child is started: the argv the supervisor executes for one process. A Launcher maps
// the plain command (the binary beside despin and its flags) to the one that runs it on its
// host (services/supervisor/host_placement.hpp); the identity when there is no rig.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace despin::services {

struct LaunchCommand {
  std::string path;               // executed with execv
  std::vector<std::string> args;  // argv[1..]
};

// (process name, binary path, flags) -> what to execute.
using Launcher = std::function<LaunchCommand(const std::string&, const std::string&, std::vector<std::string>)>;

// `c` started with normal (SCHED_OTHER) scheduling, whatever the supervisor's: chrt (util-linux).
inline LaunchCommand with_normal_scheduling(LaunchCommand c) {
  std::vector<std::string> args{"--other", "0", c.path};
  args.insert(args.end(), c.args.begin(), c.args.end());
  return {"/usr/bin/chrt", std::move(args)};
}

}  // namespace despin::services
