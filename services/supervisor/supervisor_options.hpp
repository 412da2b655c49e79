// Options of the distributed run (`despin run --mode distributed`), every timeout in one place.
#pragma once

#include <string>
#include <vector>

namespace despin::services {

struct SupervisorTimeouts {
  double discovery_s = 60;          // services must be READY by then (--discovery-timeout)
  double stall_s = 120;             // lockstep: no new pulse for this long is an error (--stall-timeout)
  double replace_grace_s = 0;       // a dead service may be replaced within this (0: fail at once)
  double end_wait_lockstep_s = 10;  // after end_of_run: for the last samples (lockstep)
  double end_wait_realtime_s = 2;   // ... (real time: what is missing then stays missing)
  double stop_s = 5;                // after RunControl STOP, before SIGTERM
  double terminate_s = 3;           // after SIGTERM, before SIGKILL
  double recorder_stop_s = 15;      // after SIGINT to the recorder, before SIGKILL
  double peer_silent_s = 3;         // a service without a heartbeat this long is named (as the twin's peer timeout)
};

struct DistributedOptions {
  std::string service_dir;          // despin-* binaries; empty: DESPIN_SERVICE_DIR, else beside despin
  std::string dds_profile;          // empty: FASTRTPS_DEFAULT_PROFILES_FILE, else the loopback default
  int domain_id = -1;               // < 0: DESPIN_DOMAIN_ID (default 0)
  int rt_priority = 0;              // SCHED_FIFO priority for the supervisor and the services (0: off)
  std::string pid_file;             // if set: "name pid" per service, one a line
  std::string record_path;          // if set: despin-recorder records every topic into this MCAP
  std::string security_dir;         // if set: DDS Security for every participant of the run (make-pki.sh)
  std::string hosts_file;           // if set: the rig file of deploy/hosts/netns-hosts.sh (docs/hil.md)
  std::vector<std::string> place;   // PROCESS=HOST: moves a process to another host of the rig
  bool console = false;             // start despin-console for the run (--console) on console_port
  bool console_attached = false;    // a despin-console started by hand takes part (--console-attached)
  int console_port = 8765;
  std::string console_counters_path;  // the started console's exit line (OUT/console.json)
  // Durable state for restarts (docs/faults.md), removed after a good run: despin-twin
  // --checkpoint (open loop: its last state; closed lockstep loop: its journal) and
  // despin-plant --journal (closed lockstep loop).
  std::string twin_checkpoint;
  std::string plant_journal;
  // Real time: the machine's own wakeup latency beside the run, each miss classified as
  // coincident with a machine stall or the software's own (machine_latency.hpp, docs/hil.md).
  bool latency_probe = false;
  SupervisorTimeouts timeouts;
};

}  // namespace despin::services
