// The figures of a distributed run for summary.json's "distributed" block: per-stage latency
// from the arrival times of each pulse's samples at the supervisor, rates, misses, services.
// Pure (no DDS): unit-tested with made-up arrival times.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "latency_stats.hpp"

namespace despin::services {

// Arrival times [ns since START] of pulse k's samples at the supervisor; -1 = not seen.
struct PulseArrival {
  int64_t state = -1, disturbance = -1, aim = -1, result = -1;
  int64_t state_written = -1;  // the TwinState's source timestamp (the twin's clock, ns)
};

class PulseArrivals {
 public:
  // Records the first arrival of each sample of seq (later repeats keep the first time).
  void state(uint64_t seq, int64_t t_ns) { first(at(seq).state, t_ns); }
  void state_written(uint64_t seq, int64_t t_ns) { first(at(seq).state_written, t_ns); }
  void disturbance(uint64_t seq, int64_t t_ns) { first(at(seq).disturbance, t_ns); }
  void aim(uint64_t seq, int64_t t_ns) { first(at(seq).aim, t_ns); }
  void result(uint64_t seq, int64_t t_ns) { first(at(seq).result, t_ns); }
  const std::vector<PulseArrival>& all() const { return slots_; }
  void reserve(uint64_t n) { slots_.reserve(n); }

 private:
  PulseArrival& at(uint64_t seq) {
    if (seq >= slots_.size()) slots_.resize(seq + 1);
    return slots_[seq];
  }
  static void first(int64_t& slot, int64_t t) {
    if (slot < 0) slot = t;
  }
  std::vector<PulseArrival> slots_;
};

struct StageLatencies {
  LatencyFigures state_to_disturbance, state_to_aim, inputs_to_result, result_to_next_state, state_to_result;
  // TwinState k to k + 1 as the twin wrote them (source timestamps): its pace, 20 ms at 50 Hz
  // in real time whatever a lossy link does to the delivery of single samples.
  LatencyFigures state_interval;
};
// Stages of pulses 0 .. pulses-1: jitter, optimiser, tracer (last of its three inputs to the
// result), twin (result to the next state), the whole pulse (state to result), and the pace.
StageLatencies stage_latencies(const std::vector<PulseArrival>& arrivals, uint64_t pulses);

struct ServiceCountersSeen {
  uint64_t samples_in = 0, samples_out = 0, deadline_misses = 0, liveliness_lost = 0;
};

struct RunFigures {
  std::string pacing;  // lockstep | realtime | scaled
  int domain_id = 0;
  uint64_t pulses = 0;
  double wall_time_s = 0.0;
  // The supervisor's start to RunControl START (children, discovery, readiness), and the end
  // of the pulses to every child stopped: the whole run is startup_s + wall_time_s + stop_s.
  double startup_s = 0.0, stop_s = 0.0;
  uint64_t deadline_misses = 0;
  uint64_t services_replaced = 0;
  StageLatencies latency;
  std::map<std::string, ServiceCountersSeen> services;
  // Samples refused by the validators, per process (the services' last heartbeat, the
  // supervisor "despin") and reason; summary.json rejected_samples.
  std::map<std::string, std::map<std::string, uint64_t>> rejected;
};
nlohmann::json to_json(const RunFigures& f);

}  // namespace despin::services
