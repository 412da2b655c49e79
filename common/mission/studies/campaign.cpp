#include "mission/studies/campaign.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "mission/runs/inproc_run.hpp"
#include "mission/outputs/mission_outputs.hpp"
#include "plot/line_plot.hpp"

namespace despin::mission {

namespace {

std::string format_value(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::vector<scenario::Override> overrides_for(const CampaignConfig& cfg,
                                              const std::vector<double>& values,
                                              uint64_t seed) {
  std::vector<scenario::Override> ov = cfg.base_overrides;
  for (size_t a = 0; a < cfg.axes.size(); ++a) {
    for (const auto& p : cfg.axes[a].paths) ov.push_back({p, format_value(values[a])});
  }
  ov.push_back({"run.seed", std::to_string(seed)});
  return ov;
}

}  // namespace

SweepAxis parse_sweep(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw std::invalid_argument("--sweep '" + text + "': expected PATH[,PATH...]=FROM:TO:STEP");
  }
  SweepAxis axis;
  std::stringstream paths(text.substr(0, eq));
  for (std::string p; std::getline(paths, p, ',');) {
    if (p.empty()) throw std::invalid_argument("--sweep '" + text + "': empty field path");
    axis.paths.push_back(p);
  }
  double from = 0, to = 0, step = 0;
  char c1 = 0, c2 = 0;
  std::stringstream range(text.substr(eq + 1));
  if (!(range >> from >> c1 >> to >> c2 >> step) || c1 != ':' || c2 != ':' || !range.eof() ||
      !std::isfinite(from) || !std::isfinite(to) || !std::isfinite(step)) {
    throw std::invalid_argument("--sweep '" + text + "': range must be FROM:TO:STEP (numbers)");
  }
  if (!(step > 0.0) || to < from) {
    throw std::invalid_argument("--sweep '" + text + "': need STEP > 0 and TO >= FROM");
  }
  const long n = std::lround(std::floor((to - from) / step + 1e-9)) + 1;
  if (n > 10000) throw std::invalid_argument("--sweep '" + text + "': more than 10000 values");
  for (long i = 0; i < n; ++i) axis.values.push_back(from + static_cast<double>(i) * step);
  return axis;
}

uint64_t sample_seed(uint64_t base_seed, int sample) {
  if (sample == 0) return base_seed;  // sample 0 reproduces a plain `despin run`
  uint64_t z = base_seed + 0x9e3779b97f4a7c15ULL * static_cast<uint64_t>(sample);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::vector<CampaignPoint> run_campaign(const CampaignConfig& cfg) {
  if (cfg.samples < 1) throw std::invalid_argument("--samples must be >= 1");
  const auto base = scenario::load_scenario(cfg.scenario_path, cfg.base_overrides);
  const uint64_t base_seed = base.proto.run().seed();

  // Cartesian product of the axes, then samples.
  std::vector<std::vector<double>> combos{{}};
  for (const auto& axis : cfg.axes) {
    std::vector<std::vector<double>> next;
    for (const auto& c : combos) {
      for (double v : axis.values) {
        auto e = c;
        e.push_back(v);
        next.push_back(std::move(e));
      }
    }
    combos = std::move(next);
  }
  std::vector<CampaignPoint> points;
  for (const auto& c : combos) {
    for (int s = 0; s < cfg.samples; ++s) points.push_back({c, s, sample_seed(base_seed, s), {}});
  }
  // Validate every scenario first: a bad value fails before any run starts.
  for (const auto& p : points) scenario::load_scenario(cfg.scenario_path, overrides_for(cfg, p.values, p.seed));

  tbb::parallel_for(size_t{0}, points.size(), [&](size_t i) {
    CampaignPoint& p = points[i];
    const auto scn = scenario::load_scenario(cfg.scenario_path, overrides_for(cfg, p.values, p.seed));
    const TargetModel model(scn);
    const auto result = run_inproc(scn, model, stop_rule(scn), p.seed);
    p.summary = summarise(result.records, result.summary_inputs);
  });
  return points;
}

void write_campaign_outputs(const CampaignConfig& cfg, const std::vector<CampaignPoint>& points,
                            const std::string& out_dir) {
  std::ostringstream csv;
  for (const auto& a : cfg.axes) {
    std::string name;
    for (const auto& p : a.paths) name += (name.empty() ? "" : "+") + p;
    csv << name << ',';
  }
  csv << "sample,seed,pulses_fired,pulses_held,delta_L_z_per_rev_kgm2_s,"
         "transverse_delta_L_per_rev_kgm2_s,energy_on_target_per_rev_J,energy_missed_J,"
         "despin_time_estimate_days,mean_power_W,max_transverse_rate_deg_s\n";
  char buf[512];
  for (const auto& p : points) {
    for (double v : p.values) csv << format_value(v) << ',';
    const auto& s = p.summary;
    std::snprintf(buf, sizeof buf, "%d,%llu,%llu,%llu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                  p.sample, static_cast<unsigned long long>(p.seed),
                  static_cast<unsigned long long>(s.pulses_fired),
                  static_cast<unsigned long long>(s.pulses_held), s.delta_L_z_per_rev_kgm2_s,
                  s.transverse_delta_L_per_rev_kgm2_s, s.energy_on_target_per_rev_J,
                  s.energy_missed_J, s.despin_time_estimate_days, s.mean_power_W,
                  s.max_transverse_rate_deg_s);
    csv << buf;
  }
  write_file_atomically(out_dir + "/campaign.csv", csv.str());

  if (cfg.axes.empty()) return;
  // Mean over samples of ΔL_z per revolution, by (second-axis value, first-axis value).
  std::map<double, std::map<double, std::pair<double, int>>> acc;
  for (const auto& p : points) {
    const double series = cfg.axes.size() > 1 ? p.values[1] : 0.0;
    auto& cell = acc[series][p.values[0]];
    cell.first += p.summary.delta_L_z_per_rev_kgm2_s * 1e3;
    cell.second += 1;
  }
  plot::LinePlot chart{"Spin-axis angular impulse per revolution", cfg.axes[0].paths[0],
                       "dL_z per revolution [g m^2/s] (mean over samples)", {}, 1000, 600};
  const unsigned colours[] = {0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd, 0xff7f0e, 0x8c564b};
  size_t k = 0;
  for (const auto& [series, cells] : acc) {
    plot::Series s;
    s.label = cfg.axes.size() > 1 ? cfg.axes[1].paths[0] + " = " + format_value(series) : "mean";
    s.rgb = colours[k++ % 6];
    s.markers = true;
    for (const auto& [x, c] : cells) {
      s.x.push_back(x);
      s.y.push_back(c.first / c.second);
    }
    chart.series.push_back(std::move(s));
  }
  plot::write_png(chart, out_dir + "/campaign.png");
}

}  // namespace despin::mission
