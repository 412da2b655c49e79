#include "machine_latency.hpp"

#include <algorithm>
#include <iostream>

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
      started_(std::chrono::steady_clock::now()) {
  realtime::ProbeOptions o;
  o.priority = priority_;
  probe_.emplace(o);
}

void MachineLatency::stop() {
  if (!probe_) return;
  cpus_ = probe_->stop();
  probe_.reset();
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
  std::sort(stalls.begin(), stalls.end(), [](const auto& a, const auto& b) { return a.due_ns < b.due_ns; });
  std::vector<int64_t> state_ns(arrivals.size(), -1);
  for (size_t k = 0; k < arrivals.size(); ++k)
    if (arrivals[k].state >= 0) state_ns[k] = start_ns + arrivals[k].state;
  const auto period_ns = static_cast<int64_t>(period_s * 1e9 + 0.5);
  const auto t0 = realtime::slot_grid_start(state_ns, period_ns);
  const realtime::MissCoincidence m =
      realtime::classify_misses(missed_seqs, arrivals.empty() ? 0 : arrivals.size() - 1, t0.value_or(start_ns), period_ns, stalls, kMarginNs);
  nlohmann::json listed = nlohmann::json::array();
  for (size_t i = 0; i < stalls.size() && i < kListed; ++i)
    listed.push_back({{"cpu", stalls[i].cpu}, {"t_s", static_cast<double>(stalls[i].due_ns - start_ns) * 1e-9},
                      {"late_ms", static_cast<double>(stalls[i].late_ns) * 1e-6}});
  // Each own miss with the arrival of its samples at the supervisor, ms into its slot (-1: not
  // seen): the stage that was late.
  nlohmann::json own = nlohmann::json::array();
  const int64_t t0_ns = t0.value_or(start_ns);
  for (size_t i = 0; i < m.own_seqs.size() && i < kListed; ++i) {
    const uint64_t k = m.own_seqs[i];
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
            << ": " << m.coincident << " coincident with a stall, " << m.own_seqs.size() << " the software's own ("
            << m.slots_with_stall << " of " << m.slots << " slots overlap a stall)" << std::endl;
  return {{"period_ms", 1.0},
          {"start_monotonic_s", static_cast<double>(start_ns) * 1e-9},  // the stalls' t_s are since then
          {"stall_threshold_ms", 2.0},
          {"priority", priority_},
          {"priority_applied", priority_applied},
          {"probe_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count()},
          {"cpus", cpus},
          {"max_ms", max_ms},
          {"stalls_over_2ms", stalls.size()},
          {"stalls_over_5ms", over5},
          {"stalls_over_10ms", over10},
          {"stalls", listed},
          {"slot_grid_known", t0.has_value()},
          {"misses", m.misses},
          {"misses_coincident", m.coincident},
          {"misses_own", m.own_seqs.size()},
          {"slots", m.slots},
          {"slots_with_stall", m.slots_with_stall},
          {"own_misses", own}};
}

}  // namespace despin::services
