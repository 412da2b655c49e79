#include "machine_latency.hpp"

#include <algorithm>
#include <iostream>

#include <pthread.h>
#include <sched.h>
#include <unistd.h>

#include "realtime/rt_processes.hpp"
#include "realtime/stall_coincidence.hpp"

namespace despin::services {

namespace {
int64_t ns_of(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
}
constexpr size_t kListed = 100;  // stalls and own misses listed in summary.json (all are counted)
// The error of the slot grid's t0 (the fastest delivery of a state to the supervisor) and the
// probe's own 1 ms period: a stall this close to a slot counts as overlapping it.
constexpr int64_t kMarginNs = 1'000'000;
}  // namespace

MachineLatency::MachineLatency(int services_priority)
    : priority_(services_priority > 0 ? std::min(services_priority + 1, 99) : 0),
      services_priority_(services_priority), started_(std::chrono::steady_clock::now()) {
  realtime::ProbeOptions o;
  o.priority = priority_;
  probe_.emplace(o);
  if (services_priority_ > 0) {
    o.priority = services_priority_;
    level_probe_.emplace(o);
    watcher_ = std::thread([this] { watch_others(); });
  }
}

MachineLatency::~MachineLatency() { stop(); }

void MachineLatency::watch_others() {
  sched_param p{};
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &p);  // not at the supervisor's inherited FIFO level
  while (!stop_watch_) {
    for (const auto& r : realtime::realtime_processes(services_priority_, getpid()))
      others_.emplace(r.pid, r.comm + " (FIFO " + std::to_string(r.priority) + ")");
    for (int i = 0; i < 10 && !stop_watch_; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

void MachineLatency::stop() {
  if (!probe_) return;
  cpus_ = probe_->stop();
  probe_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  probe_.reset();
  if (level_probe_) level_cpus_ = level_probe_->stop();
  level_probe_.reset();
  stop_watch_ = true;
  if (watcher_.joinable()) watcher_.join();
}

nlohmann::json MachineLatency::report(const std::vector<uint64_t>& missed_seqs,
                                      const std::vector<PulseArrival>& arrivals,
                                      std::chrono::steady_clock::time_point clock_start, double period_s) {
  stop();
  const int64_t start_ns = ns_of(clock_start);
  std::vector<realtime::Stall> stalls;
  nlohmann::json cpus = nlohmann::json::array();
  double max_ms = 0.0;
  uint64_t over5 = 0, over10 = 0;
  bool priority_applied = !cpus_.empty();
  for (const auto& c : cpus_) {
    stalls.insert(stalls.end(), c.stalls.begin(), c.stalls.end());
    max_ms = std::max(max_ms, c.max_late_ms);
    over5 += c.over_5ms;
    over10 += c.over_10ms;
    priority_applied = priority_applied && (priority_ <= 0 || c.priority_applied);
    cpus.push_back({{"cpu", c.cpu}, {"priority_applied", c.priority_applied}, {"pinned", c.pinned},
                    {"wakeups", c.wakeups}, {"mean_late_us", c.mean_late_us}, {"max_late_ms", c.max_late_ms},
                    {"over_2ms", c.over_2ms}, {"over_5ms", c.over_5ms}, {"over_10ms", c.over_10ms}});
  }
  nlohmann::json level_json = nlohmann::json::array();
  for (const auto& c : level_cpus_)
    level_json.push_back({{"cpu", c.cpu}, {"max_late_ms", c.max_late_ms}, {"over_2ms", c.over_2ms},
                          {"over_5ms", c.over_5ms}, {"over_10ms", c.over_10ms}});
  std::sort(stalls.begin(), stalls.end(), [](const auto& a, const auto& b) { return a.due_ns < b.due_ns; });
  std::vector<int64_t> state_ns(arrivals.size(), -1);
  for (size_t k = 0; k < arrivals.size(); ++k)
    if (arrivals[k].state >= 0) state_ns[k] = start_ns + arrivals[k].state;
  const auto period_ns = static_cast<int64_t>(period_s * 1e9 + 0.5);
  const auto t0 = realtime::slot_grid_start(state_ns, period_ns);
  const uint64_t slots = arrivals.empty() ? 0 : arrivals.size() - 1;
  const realtime::MissCoincidence m =
      realtime::classify_misses(missed_seqs, slots, t0.value_or(start_ns), period_ns, stalls, kMarginNs);
  // The rest against the stalls at the services' level: contention with another real-time
  // process, when one ran; else those misses stay the software's own.
  std::vector<realtime::Stall> level_stalls;
  for (const auto& c : level_cpus_) level_stalls.insert(level_stalls.end(), c.stalls.begin(), c.stalls.end());
  realtime::MissCoincidence level =
      realtime::classify_misses(m.own_seqs, slots, t0.value_or(start_ns), period_ns, level_stalls, kMarginNs);
  if (others_.empty()) {
    level.own_seqs = m.own_seqs;
    level.coincident = 0;
  }
  // State-to-result over the slots that overlap no stall (of the machine, or at the services'
  // level when another real-time process ran): what the software takes when the machine lets
  // it run. The p99 over all slots is the machine's as much as the software's (docs/hil.md).
  std::vector<realtime::Stall> all_stalls = stalls;
  if (!others_.empty()) all_stalls.insert(all_stalls.end(), level_stalls.begin(), level_stalls.end());
  const std::vector<bool> stalled =
      realtime::slots_overlapping_stalls(slots, t0.value_or(start_ns), period_ns, all_stalls, kMarginNs);
  std::vector<double> stall_free_ms;
  for (uint64_t k = 0; k < slots; ++k)
    if (!stalled[k] && arrivals[k].state >= 0 && arrivals[k].result >= 0)
      stall_free_ms.push_back(static_cast<double>(arrivals[k].result - arrivals[k].state) * 1e-6);
  const LatencyFigures stall_free = latency_figures(stall_free_ms);
  nlohmann::json others = nlohmann::json::array();
  for (const auto& [pid, what] : others_)
    if (others.size() < 20) others.push_back(std::to_string(pid) + " " + what);
  nlohmann::json listed = nlohmann::json::array();
  for (size_t i = 0; i < stalls.size() && i < kListed; ++i)
    listed.push_back({{"cpu", stalls[i].cpu}, {"t_s", static_cast<double>(stalls[i].due_ns - start_ns) * 1e-9},
                      {"late_ms", static_cast<double>(stalls[i].late_ns) * 1e-6}});
  // Each own miss with the arrival of its samples at the supervisor, ms into its slot (-1: not
  // seen): the stage that was late.
  nlohmann::json own = nlohmann::json::array();
  const int64_t t0_ns = t0.value_or(start_ns);
  for (size_t i = 0; i < level.own_seqs.size() && i < kListed; ++i) {
    const uint64_t k = level.own_seqs[i];
    const int64_t slot_ns = t0_ns + static_cast<int64_t>(k) * period_ns - start_ns;
    const auto at = [&](int64_t t) { return t < 0 ? -1.0 : static_cast<double>(t - slot_ns) * 1e-6; };
    const PulseArrival a = k < arrivals.size() ? arrivals[k] : PulseArrival{};
    own.push_back({{"seq", k}, {"state_ms", at(a.state)}, {"disturbance_ms", at(a.disturbance)},
                   {"aim_ms", at(a.aim)}, {"result_ms", at(a.result)},
                   {"next_state_ms", k + 1 < arrivals.size() ? at(arrivals[k + 1].state) : -1.0}});
  }
  std::cerr << "despin run: machine latency probe (" << cpus_.size() << " CPUs, SCHED_FIFO " << priority_
            << (priority_applied ? "" : " NOT applied") << ", 1 ms): max " << max_ms << " ms, " << stalls.size()
            << " stalls > 2 ms, " << over5 << " > 5 ms, " << over10 << " > 10 ms; deadline misses " << m.misses
            << ": " << m.coincident << " coincident with a stall, " << level.coincident
            << " contention with another real-time process, " << level.own_seqs.size() << " the software's own ("
            << m.slots_with_stall << " of " << m.slots << " slots overlap a stall; " << others_.size()
            << " other real-time processes ran); state-to-result over the " << stall_free.count
            << " slots without a stall: p50 " << stall_free.p50_ms << " p99 " << stall_free.p99_ms << " ms" << std::endl;
  return {{"period_ms", 1.0},
          {"start_monotonic_s", static_cast<double>(start_ns) * 1e-9},  // the stalls' t_s are since then
          {"stall_threshold_ms", 2.0},
          {"priority", priority_},
          {"priority_applied", priority_applied},
          {"probe_s", probe_s_},
          {"cpus", cpus},
          {"max_ms", max_ms},
          {"stalls_over_2ms", stalls.size()},
          {"stalls_over_5ms", over5},
          {"stalls_over_10ms", over10},
          {"stalls", listed},
          {"slot_grid_known", t0.has_value()},
          {"misses", m.misses},
          {"misses_coincident", m.coincident},
          {"misses_contention", level.coincident},
          {"misses_own", level.own_seqs.size()},
          {"other_rt_processes", others},
          {"other_rt_process_count", others_.size()},
          {"services_level_cpus", level_json},
          {"slots", m.slots},
          {"slots_with_stall", m.slots_with_stall},
          {"state_to_result_stall_free_ms", to_json(stall_free)},
          {"own_misses", own}};
}

}  // namespace despin::services
