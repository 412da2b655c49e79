// What every despin service process shares (docs/architecture.md, "service kit"): the common flags, the
// scenario (from --scenario or from the latched ScenarioAnnouncement), RunControl, the
// ServiceStatus heartbeat and the discovery wait. A service adapter owns its own pulse-cycle
// readers and writers; the shell owns the control-plane ones below.
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "scenario/scenario_loader.hpp"
#include "kit/stop_signals.hpp"
#include "kit/take_valid.hpp"

namespace despin::services {

struct ServiceOptions {
  std::string scenario_path;          // --scenario; empty: wait for a ScenarioAnnouncement
  std::vector<std::string> sets;      // --set path=value (with --scenario only)
  std::string dds_profile;            // --dds-profile
  int domain_id = -1;                 // --domain; < 0: DESPIN_DOMAIN_ID (default 0)
  std::string target_id;              // --target-id; empty: the announced one / scenario target name
  // --observers: processes of the topology besides the services that take part in the run
  // (the supervisor "despin", the recorder "despin-recorder"); their readers are awaited too.
  std::vector<std::string> observers = {"despin"};
  double discovery_timeout_s = 30.0;  // --discovery-timeout
  double scenario_timeout_s = 60.0;   // --scenario-timeout
  bool allow_lan = false;             // --dds-allow-lan
  std::string security_dir;           // --security-dir: DDS Security identities (make-pki.sh); empty: none
  int rt_priority = 0;                // --rt-priority: SCHED_FIFO priority 1..99 (0: normal scheduling)
  // Not a flag: participant names accepted as writers of every topic besides the topology's
  // publishers (a test harness that plays every peer from one participant).
  std::vector<std::string> extra_writers;
};

// Adds the flags above to a service's command line (their help text is the service's docs).
void add_service_flags(CLI::App& app, ServiceOptions& options);

// Real-time scheduling for the whole process (every thread created afterwards inherits it):
// call first in main(). Without the privilege (CAP_SYS_NICE) it warns and carries on.
void set_rt_priority(int priority, const std::string& name);

dds::ParticipantOptions participant_options(const ServiceOptions& options, const std::string& name);

// Runs a service's body: any exception becomes "<name>: <message>" on stderr and exit 1.
int guarded_service(const std::string& name, const std::function<int()>& body);

// Loads scenario text received over DDS (written to a private temporary file, loaded, removed).
// `hash` is the announcement's FNV-1a 64 of the text; a mismatch throws.
scenario::LoadedScenario load_scenario_text(const std::string& text, uint64_t hash,
                                            const std::string& service_name);

struct ServiceCounters {
  uint64_t last_seq = 0;
  double t_s = 0.0;
  uint64_t samples_in = 0;
  uint64_t samples_out = 0;
  uint64_t deadline_misses = 0;
  uint64_t liveliness_lost = 0;
  Rejections rejected;  // samples refused, per reason (wire/sample_checks.hpp)
};

class ServiceShell {
  dds::Reader<despin::ScenarioAnnouncement> scenario_in_;  // the run's scenario (latched)
  dds::Reader<despin::RunControl> control_in_;             // START / PAUSE / RESUME / STOP (latched)
  dds::Writer<despin::ServiceStatus> status_out_;          // heartbeat, 4 Hz, state and counters

 public:
  ServiceShell(dds::Participant& participant, std::string name, ServiceOptions options,
               Wakeup& wakeup);

  const std::string& name() const { return name_; }
  const ServiceOptions& options() const { return options_; }
  Wakeup& wakeup() { return wakeup_; }
  // Valid after obtain_scenario().
  const std::string& target_id() const { return target_id_; }

  // --scenario FILE (with --set), else the latest ScenarioAnnouncement (waits up to
  // --scenario-timeout; throws naming the timeout). Sets target_id().
  scenario::LoadedScenario obtain_scenario();

  // The peers of this process in the run, from the topology (deploy/topology/despin.topology):
  // the services the supervisor launches for this scenario (despin-plant only in a closed
  // loop) and the --observers. Valid after obtain_scenario().
  std::vector<const topology::Process*> peers_reading(std::string_view type) const;
  std::vector<const topology::Process*> peers_writing(std::string_view type) const;
  // The services among them that beat a heartbeat (watched by the twin).
  std::vector<std::string> heartbeat_peers() const;
  // "" when the endpoint has matched every peer the topology gives it, else what is missing
  // ("TwinState readers: despin-jitter, despin-tracer, despin (2 of 4 matched)"). Throws
  // std::logic_error when the topology does not give this process that endpoint.
  template <class T>
  std::string missing_readers(dds::Writer<T>& w) const {
    return missing_endpoints(dds::TopicTraits<T>::type, true, w.status().matched_readers);
  }
  template <class T>
  std::string missing_writers(dds::Reader<T>& r) const {
    return missing_endpoints(dds::TopicTraits<T>::type, false, r.status().matched_writers);
  }

  // kit/take_valid.hpp accept_topology_writers with this shell's extra_writers.
  template <class T>
  void accept_topology_writers(dds::Reader<T>& r) const {
    services::accept_topology_writers(r, options_.extra_writers);
  }

  // Waits until `missing()` returns "" (every endpoint matched), beating STARTING meanwhile;
  // throws "<what is missing> after N s" at --discovery-timeout. False if stopped first.
  bool wait_until_ready(const std::function<std::string()>& missing);
  // Waits for RunControl START (beats READY). False if stopped first.
  bool wait_for_start(const ServiceCounters& counters);

  // Takes RunControl samples: STOP requests stop, PAUSE / RESUME toggle paused(), HOLD FIRE /
  // RELEASE FIRE toggle fire_held().
  void poll_control();
  bool stopping() const { return wakeup_.stop_requested(); }
  bool paused() const { return paused_; }
  // The operator's HOLD FIRE (docs/console.md): the optimiser aims no pulse while it is on.
  bool fire_held() const { return fire_held_; }

  // Publishes a ServiceStatus when 250 ms have passed since the last one (or `force`).
  void beat(despin::ServiceState state, const ServiceCounters& counters,
            const std::string& detail = {}, bool force = false);

 private:
  std::string name_;
  std::string missing_endpoints(std::string_view type, bool readers, int have) const;
  bool peer_in_run(const topology::Process& p) const;

  ServiceOptions options_;
  Wakeup& wakeup_;
  bool closed_loop_ = false;  // the scenario's resync policy is not none
  std::string target_id_;
  Rejections rejected_;  // RunControl and ScenarioAnnouncement samples refused
  bool started_ = false, paused_ = false, fire_held_ = false;
  uint64_t beat_seq_ = 0;
  std::chrono::steady_clock::time_point last_beat_{};
};

// "what (n of m matched)" for missing(): "" when have >= want.
std::string missing_peers(const std::string& what, int have, int want);
// The first non-empty of `missing` ("" when all are).
std::string first_missing(std::initializer_list<std::string> missing);

}  // namespace despin::services
