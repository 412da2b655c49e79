#include "run_report.hpp"

#include <algorithm>

namespace despin::services {

StageLatencies stage_latencies(const std::vector<PulseArrival>& arrivals, uint64_t pulses) {
  std::vector<double> jitter, aim, tracer, twin, cycle, pace;
  const auto ms = [](int64_t a, int64_t b) { return static_cast<double>(b - a) * 1e-6; };
  for (uint64_t k = 0; k < pulses && k < arrivals.size(); ++k) {
    const PulseArrival& p = arrivals[k];
    if (p.state < 0) continue;
    if (k + 1 < arrivals.size() && p.state_written >= 0 && arrivals[k + 1].state_written >= 0)
      pace.push_back(ms(p.state_written, arrivals[k + 1].state_written));
    if (p.disturbance >= 0) jitter.push_back(ms(p.state, p.disturbance));
    if (p.aim >= 0) aim.push_back(ms(p.state, p.aim));
    if (p.result >= 0) {
      tracer.push_back(ms(std::max({p.state, p.aim, p.disturbance}), p.result));
      cycle.push_back(ms(p.state, p.result));
      if (k + 1 < arrivals.size() && arrivals[k + 1].state >= 0) twin.push_back(ms(p.result, arrivals[k + 1].state));
    }
  }
  return {latency_figures(jitter), latency_figures(aim), latency_figures(tracer), latency_figures(twin),
          latency_figures(cycle), latency_figures(pace)};
}

nlohmann::json to_json(const RunFigures& f) {
  nlohmann::json services = nlohmann::json::object();
  for (const auto& [name, s] : f.services) {
    services[name] = {{"samples_in", s.samples_in}, {"samples_out", s.samples_out},
                      {"deadline_misses", s.deadline_misses}, {"liveliness_lost", s.liveliness_lost}};
  }
  nlohmann::json rejected = nlohmann::json::object();
  for (const auto& [name, reasons] : f.rejected) {
    if (!reasons.empty()) rejected[name] = reasons;
  }
  return {{"pacing", f.pacing},
          {"domain_id", f.domain_id},
          {"pulses", f.pulses},
          {"wall_time_s", f.wall_time_s},
          {"pulses_per_s", f.wall_time_s > 0 ? static_cast<double>(f.pulses) / f.wall_time_s : 0.0},
          {"startup_s", f.startup_s},
          {"stop_s", f.stop_s},
          {"deadline_misses", f.deadline_misses},
          {"services_replaced", f.services_replaced},
          {"latency_ms", {{"state_to_disturbance", to_json(f.latency.state_to_disturbance)},
                          {"state_to_aim", to_json(f.latency.state_to_aim)},
                          {"inputs_to_result", to_json(f.latency.inputs_to_result)},
                          {"result_to_next_state", to_json(f.latency.result_to_next_state)},
                          {"state_to_result", to_json(f.latency.state_to_result)},
                          {"state_interval", to_json(f.latency.state_interval)}}},
          {"services", services},
          {"rejected_samples", rejected}};
}

}  // namespace despin::services
