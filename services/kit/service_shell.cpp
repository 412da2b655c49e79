#include "kit/service_shell.hpp"

#include <sys/mman.h>

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "dds/scenario_hash.hpp"
#include "mission/estimation/estimator_config.hpp"
#include "scenario/override.hpp"

namespace despin::services {

namespace {
using Clock = std::chrono::steady_clock;
std::chrono::nanoseconds seconds(double s) {
  return std::chrono::nanoseconds(static_cast<int64_t>(s * 1e9));
}
std::string fmt_s(double s) {
  std::ostringstream o;
  o << s << " s";
  return o.str();
}
}  // namespace

void add_service_flags(CLI::App& app, ServiceOptions& o) {
  app.add_option("--scenario", o.scenario_path,
                 "scenario file (.pbtxt); without it the service waits for the latched "
                 "ScenarioAnnouncement of a front door (despin run --mode distributed)");
  app.add_option("--set", o.sets, "override a scenario field, path=value (with --scenario; repeatable)");
  app.add_option("--dds-profile", o.dds_profile,
                 "Fast DDS profile file (default: FASTRTPS_DEFAULT_PROFILES_FILE, else "
                 "deploy/dds/fastdds-loopback.xml)");
  app.add_option("--domain", o.domain_id, "DDS domain id 0..232 (default: DESPIN_DOMAIN_ID, else 0)");
  app.add_option("--target-id", o.target_id,
                 "target instance key (default: the announced one, else the scenario's target name)");
  app.add_option("--observers", o.observers,
                 "processes besides the services whose readers to wait for before READY: despin (the "
                 "supervisor), despin-recorder, despin-console; 'none' standalone")
      ->delimiter(',')
      ->capture_default_str()
      ->check([](const std::string& v) -> std::string {
        if (v == "none") return {};
        try {
          const auto& p = topology::process(v);
          if (p.launch() != topology::SUPERVISOR && p.launch() != topology::RECORDING && p.launch() != topology::CONSOLE)
            return v + " is a service, not an observer (allowed: despin, despin-recorder, despin-console, none)";
          return {};
        } catch (const std::exception& e) {
          return e.what();
        }
      });
  app.add_option("--discovery-timeout", o.discovery_timeout_s,
                 "seconds to wait for the peers of every topic before failing")->check(CLI::PositiveNumber);
  app.add_option("--scenario-timeout", o.scenario_timeout_s,
                 "seconds to wait for a ScenarioAnnouncement before failing")->check(CLI::PositiveNumber);
  app.add_option("--rt-priority", o.rt_priority,
                 "run under SCHED_FIFO with this priority (1..99; 0 = normal scheduling), for "
                 "real-time pacing on a loaded host; needs CAP_SYS_NICE")->check(CLI::Range(0, 99));
  app.add_option("--security-dir", o.security_dir,
                 "DDS Security: a deploy/security/make-pki.sh directory; the service authenticates "
                 "as its topology process, with its permissions, every RTPS message encrypted (docs/security.md); "
                 "without it the service runs without DDS Security");
  app.add_flag("--dds-allow-lan", o.allow_lan,
               "accept a non-loopback profile (deploy/dds/fastdds-lan.xml); never in tests");
}

void set_rt_priority(int priority, const std::string& name) {
  if (priority <= 0) return;
  sched_param p{};
  p.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &p) != 0) {
    std::cerr << name << ": --rt-priority " << priority << " not applied (" << std::strerror(errno)
              << "); running with normal scheduling" << std::endl;
    return;
  }
  // Every thread made from here on (DDS receive and event threads, TBB workers) inherits the
  // policy. Memory is locked as it is touched (MCL_ONFAULT: no pre-faulting of reserved
  // address space), so a page a real-time thread uses is never reclaimed and faulted back
  // from disk under other processes' memory pressure.
  if (mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) != 0) {
    std::cerr << name << ": memory not locked (" << std::strerror(errno) << "); running unlocked" << std::endl;
  }
}

dds::ParticipantOptions participant_options(const ServiceOptions& o, const std::string& name) {
  dds::ParticipantOptions p;
  p.profile_file = o.dds_profile;
  p.domain_id = o.domain_id;
  p.name = name;
  p.allow_non_loopback = o.allow_lan;
  p.security_dir = o.security_dir;
  return p;
}

int guarded_service(const std::string& name, const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    std::cerr << name << ": " << e.what() << std::endl;
    return 1;
  }
}

scenario::LoadedScenario load_scenario_text(const std::string& text, uint64_t hash,
                                            const std::string& service_name) {
  if (dds::scenario_hash(text) != hash) {
    throw std::runtime_error("ScenarioAnnouncement: scenario_hash does not match the text (" +
                             std::to_string(hash) + " announced, " +
                             std::to_string(dds::scenario_hash(text)) + " computed)");
  }
  const auto path = std::filesystem::temp_directory_path() /
                    (service_name + "-" + std::to_string(getpid()) + "-scenario.pbtxt");
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f << text;
    if (!f) throw std::runtime_error("cannot write " + path.string());
  }
  try {
    auto scn = scenario::load_scenario(path.string());
    std::filesystem::remove(path);
    return scn;
  } catch (const std::exception& e) {
    std::filesystem::remove(path);
    throw std::runtime_error(std::string("announced scenario: ") + e.what());
  }
}

std::string missing_peers(const std::string& what, int have, int want) {
  if (have >= want) return {};
  return what + " (" + std::to_string(have) + " of " + std::to_string(want) + " matched)";
}

std::string first_missing(std::initializer_list<std::string> missing) {
  for (const auto& m : missing)
    if (!m.empty()) return m;
  return {};
}

bool ServiceShell::peer_in_run(const topology::Process& p) const {
  if (p.name() == name_) return false;
  switch (p.launch()) {
    case topology::ALWAYS: return true;
    case topology::CLOSED_LOOP: return closed_loop_;
    case topology::SUPERVISOR:
    case topology::RECORDING:
    case topology::CONSOLE:
      return std::find(options_.observers.begin(), options_.observers.end(), p.name()) != options_.observers.end();
    default: return false;
  }
}

std::vector<const topology::Process*> ServiceShell::peers_reading(std::string_view type) const {
  std::vector<const topology::Process*> out;
  for (const auto& p : topology::despin_topology().process())
    if (peer_in_run(p) && topology::subscribes(p, type)) out.push_back(&p);
  return out;
}

std::vector<const topology::Process*> ServiceShell::peers_writing(std::string_view type) const {
  std::vector<const topology::Process*> out;
  for (const auto& p : topology::despin_topology().process())
    if (peer_in_run(p) && topology::publishes(p, type)) out.push_back(&p);
  return out;
}

std::vector<std::string> ServiceShell::heartbeat_peers() const {
  std::vector<std::string> out;
  for (const auto& p : topology::despin_topology().process())
    if (peer_in_run(p) && p.heartbeat()) out.push_back(p.name());
  return out;
}

std::string ServiceShell::missing_endpoints(std::string_view type, bool readers, int have) const {
  const topology::Process& self = topology::process(name_);
  if (readers ? !topology::publishes(self, type) : !topology::subscribes(self, type)) {
    throw std::logic_error(name_ + (readers ? " writes " : " reads ") + std::string(type) +
                           " but deploy/topology/despin.topology does not say so");
  }
  const auto peers = readers ? peers_reading(type) : peers_writing(type);
  return missing_peers(std::string(type) + (readers ? " readers: " : " writers: ") + topology::names(peers), have,
                       static_cast<int>(peers.size()));
}

ServiceShell::ServiceShell(dds::Participant& participant, std::string name,
                           ServiceOptions options, Wakeup& wakeup)
    // The last heartbeat is waited for until every reader acknowledged it (beat()): with the
    // profile's heartbeat each service's exit would wait up to 0.1 s for the console and the
    // recorder, as the twin's last MissionForecast did (twin_service.cpp).
    : scenario_in_(participant), control_in_(participant),
      status_out_(participant, dds::topic_name<despin::ServiceStatus>(), dds::profile_name<despin::ServiceStatus>(),
                  dds::kPromptAckHeartbeat),
      name_(std::move(name)), options_(std::move(options)), wakeup_(wakeup) {
  scenario_in_.on_data([this] { wakeup_.notify(); });
  control_in_.on_data([this] { wakeup_.notify(); });
  rejected_.set_who(name_);
  accept_topology_writers(scenario_in_);
  accept_topology_writers(control_in_);
}

std::vector<std::string> topology_publishers(std::string_view type) {
  std::vector<std::string> out;
  for (const auto& p : topology::despin_topology().process())
    if (topology::publishes(p, type)) out.push_back(p.name());
  return out;
}

scenario::LoadedScenario ServiceShell::obtain_scenario() {
  if (!options_.scenario_path.empty()) {
    std::vector<scenario::Override> overrides;
    for (const auto& s : options_.sets) overrides.push_back(scenario::parse_override(s));
    auto scn = scenario::load_scenario(options_.scenario_path, overrides);
    target_id_ = options_.target_id.empty() ? scn.proto.target().name() : options_.target_id;
    closed_loop_ = mission::resync_policy(scn) != mission::ResyncPolicy::kNone;
    return scn;
  }
  if (!options_.sets.empty()) throw std::runtime_error("--set needs --scenario");
  const auto deadline = Clock::now() + seconds(options_.scenario_timeout_s);
  while (!stopping()) {
    const uint64_t gen = wakeup_.generation();
    beat(despin::SERVICE_STARTING, {}, "waiting for a ScenarioAnnouncement");
    std::optional<despin::ScenarioAnnouncement> latest;
    const auto check = [&](const despin::ScenarioAnnouncement& a) -> Rejection {
      if (!options_.target_id.empty() && a.target_id() != options_.target_id) return "";  // another target's
      return check_announcement(a);
    };
    while (auto a = take_valid(scenario_in_, rejected_, check)) latest = std::move(a);
    if (latest) {
      target_id_ = latest->target_id();
      auto scn = load_scenario_text(latest->scenario_text(), latest->scenario_hash(), name_);
      closed_loop_ = mission::resync_policy(scn) != mission::ResyncPolicy::kNone;
      return scn;
    }
    if (Clock::now() >= deadline) {
      throw std::runtime_error("no ScenarioAnnouncement" +
                               (options_.target_id.empty() ? std::string()
                                                           : " for target '" + options_.target_id + "'") +
                               " within " + fmt_s(options_.scenario_timeout_s) +
                               " (start despin run --mode distributed, or pass --scenario FILE)");
    }
    wakeup_.wait(gen, std::min(deadline, Clock::now() + std::chrono::milliseconds(100)));
  }
  throw std::runtime_error("stopped before a scenario arrived");
}

bool ServiceShell::wait_until_ready(const std::function<std::string()>& missing) {
  const auto deadline = Clock::now() + seconds(options_.discovery_timeout_s);
  for (;;) {
    poll_control();
    if (stopping()) return false;
    const std::string m = missing();
    if (m.empty()) return true;
    beat(despin::SERVICE_STARTING, {}, "waiting for " + m);
    if (Clock::now() >= deadline) {
      throw std::runtime_error("missing peer: " + m + " after " +
                               fmt_s(options_.discovery_timeout_s));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

bool ServiceShell::wait_for_start(const ServiceCounters& counters) {
  beat(despin::SERVICE_READY, counters, {}, true);
  while (!started_) {
    const uint64_t gen = wakeup_.generation();
    poll_control();
    if (stopping()) return false;
    if (started_) break;
    beat(despin::SERVICE_READY, counters);
    wakeup_.wait(gen, Clock::now() + std::chrono::milliseconds(100));
  }
  return !stopping();
}

void ServiceShell::poll_control() {
  const auto check = [&](const despin::RunControl& c) {
    return check_run_control(c, target_id_, {started_, paused_, fire_held_});
  };
  while (auto c = take_valid(control_in_, rejected_, check)) {
    // fire_held carries the operator's HOLD FIRE through the other commands (a restarted
    // service learns it from the console's latched PAUSE as well); the supervisor's are false.
    if (c->fire_held()) fire_held_ = true;
    switch (c->command()) {
      case despin::RUN_START: started_ = true; paused_ = false; break;
      case despin::RUN_PAUSE: started_ = true; paused_ = true; break;
      case despin::RUN_RESUME: started_ = true; paused_ = false; break;
      case despin::RUN_STOP: wakeup_.request_stop(); break;
      case despin::RUN_HOLD_FIRE: started_ = true; fire_held_ = true; break;
      case despin::RUN_RELEASE_FIRE: started_ = true; fire_held_ = false; break;
    }
  }
}

void ServiceShell::beat(despin::ServiceState state, const ServiceCounters& c,
                        const std::string& detail, bool force) {
  const auto now = Clock::now();
  if (!force && now - last_beat_ < std::chrono::milliseconds(250)) return;
  last_beat_ = now;
  despin::ServiceStatus s;
  s.seq(beat_seq_++);
  s.t_s(c.t_s);
  s.service_name(name_);
  s.target_id(target_id_);
  s.state(state);
  s.last_seq(c.last_seq);
  s.samples_in(c.samples_in);
  s.samples_out(c.samples_out);
  s.deadline_misses(c.deadline_misses);
  s.liveliness_lost(c.liveliness_lost);
  s.detail("pid " + std::to_string(getpid()) + (detail.empty() ? "" : "; " + detail));
  std::map<std::string, uint64_t> rejected = rejected_.counts();
  for (const auto& [reason, n] : c.rejected.counts()) rejected[reason] += n;
  for (const auto& [reason, n] : rejected) {
    s.rejected_reasons().push_back(reason);
    s.rejected_counts().push_back(n);
  }
  status_out_.write(s);
  // The last heartbeat holds the final counters the supervisor reports (summary.json): a service
  // exiting right after it could leave it unsent or unrepaired, and the supervisor would keep the
  // one before, up to 250 ms older (a 100 Hz rig: 14 PulseResults short, 1 CI run in 4). Bounded:
  // a reader that died does not hold the stop.
  if (state == despin::SERVICE_STOPPING || state == despin::SERVICE_FAILED)
    status_out_.wait_for_acknowledgments(std::chrono::seconds(1));
}

}  // namespace despin::services
