#include "latency_stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace despin::services {

LatencyFigures latency_figures(std::vector<double> s) {
  LatencyFigures f;
  f.count = s.size();
  if (s.empty()) return f;
  std::sort(s.begin(), s.end());
  const auto rank = [&](double p) {
    const size_t r = static_cast<size_t>(std::ceil(p / 100.0 * static_cast<double>(s.size())));
    return s[std::clamp<size_t>(r, 1, s.size()) - 1];
  };
  f.p50_ms = rank(50.0);
  f.p99_ms = rank(99.0);
  f.max_ms = s.back();
  f.mean_ms = std::accumulate(s.begin(), s.end(), 0.0) / static_cast<double>(s.size());
  return f;
}

nlohmann::json to_json(const LatencyFigures& f) {
  return {{"count", f.count}, {"p50_ms", f.p50_ms}, {"p99_ms", f.p99_ms},
          {"max_ms", f.max_ms}, {"mean_ms", f.mean_ms}};
}

}  // namespace despin::services
