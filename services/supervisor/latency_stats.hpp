// Per-stage latency figures of a distributed run (p50 / p99 / max), as summary.json reports them.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace despin::services {

struct LatencyFigures {
  size_t count = 0;
  double p50_ms = 0.0, p99_ms = 0.0, max_ms = 0.0, mean_ms = 0.0;
};

// Nearest-rank percentiles (p-th percentile = the ceil(p/100 · n)-th smallest sample).
LatencyFigures latency_figures(std::vector<double> samples_ms);
nlohmann::json to_json(const LatencyFigures& f);

}  // namespace despin::services
