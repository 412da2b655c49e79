// What despin-console costs a distributed lockstep run: the whole run's wall time (the call of
// run_distributed: children, discovery, START, the pulses, the stop, the join) with a console
// taking part (`despin run --console`: the services also wait for its readers, it takes every
// sample as raw CDR, derives the Foxglove channels and keeps the history) over the same run
// without, measured in pairs in the same process, interleaved and alternating which goes first
// (A B, B A, A B, ...), so that a drift of the machine's load falls on both. Three settings:
// light (400 pulses, map 32, 2000 rays, 2 candidates, jitter 40 µrad: DDS traffic is most of
// a pulse, the worst case), the reference DMSP settings (200 pulses, insecure, not recorded)
// and the main job itself (deploy/quickstart.sh's run: the scenario as it is, one revolution,
// 380 pulses, DDS Security on with the default PKI, despin-recorder writing the MCAP).
// Figure of merit, printed at the end, one line per settings: the median of the pairs' ratios
// with / without, its 95 % distribution-free confidence interval (order statistics of the
// pairs' ratios, binomial ranks) and their spread (goal: median <= 1.05), with the phases
// behind it (medians of startup_s, wall_time_s = START to the end, stop_s) and the CPU the
// run's children used.
// No WebSocket client is connected (bench_console measures forwarding to one).
// DESPIN_BENCH_PAIRS pairs per settings (default 7); DESPIN_DOMAIN_ID (default 191 here); the
// loopback profiles (set by default, deploy/dds); DESPIN_BENCH_SERVICE_DIR the programs' folder
// (default the build's bin/); DESPIN_PKI_DIR the main job's PKI (default build/etc/despin/pki,
// made by deploy/security/make-pki.sh; the main job's settings are skipped without one).
#include <arpa/inet.h>
#include <benchmark/benchmark.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "distributed_run.hpp"
#include "mission/runs/inproc_run.hpp"
#include "scenario/scenario_loader.hpp"

namespace {
using namespace despin;

struct RunFigures {
  double whole_s, startup_s, run_s, stop_s, children_cpu_s, pulses_per_s;
};
struct Pairs {
  std::vector<RunFigures> with, without;
  std::vector<double> ratio;  // whole_s with / without, per pair
  std::vector<double> load;   // 1-minute load average after each pair
};
enum Settings { kLight = 0, kReference = 1, kMainJob = 2 };
Pairs g_pairs[3];

// A loopback port free now (the kernel's pick for port 0).
int free_port() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t n = sizeof a;
  bind(s, reinterpret_cast<sockaddr*>(&a), sizeof a);
  getsockname(s, reinterpret_cast<sockaddr*>(&a), &n);
  close(s);
  return ntohs(a.sin_port);
}

double children_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double load_average() {
  std::ifstream f("/proc/loadavg");
  double l = 0;
  f >> l;
  return l;
}

std::string main_job_pki_dir() {
  const char* d = std::getenv("DESPIN_PKI_DIR");
  const std::string dir = d && *d ? d : DESPIN_BIN_DIR "/../etc/despin/pki";
  return std::ifstream(dir + "/ca.pem").good() ? dir : "";
}

RunFigures one_run(const scenario::LoadedScenario& scn, const mission::StopRule& stop, bool console, Settings which) {
  services::DistributedOptions opt;
  if (which == kMainJob) {  // as deploy/quickstart.sh: secure, recorded
    opt.security_dir = main_job_pki_dir();
    opt.record_path = "/tmp/despin_bench_console_" + std::to_string(::getpid()) + ".mcap";
  }
  // DESPIN_BENCH_SERVICE_DIR: another folder of the despin-* programs (e.g. wrappers that run
  // the console under another scheduling policy, docs/console.md); default the build's bin/.
  const char* dir = std::getenv("DESPIN_BENCH_SERVICE_DIR");
  opt.service_dir = dir && *dir ? dir : DESPIN_BIN_DIR;
  opt.console = console;
  opt.console_port = free_port();
  opt.console_counters_path = "/tmp/despin_bench_console_" + std::to_string(::getpid()) + ".json";
  const double cpu0 = children_cpu_s();
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = services::run_distributed(scn, stop, opt);
  const double whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // DESPIN_BENCH_TRACE_RUNS=1: one line per run, to see what the medians are made of.
  if (std::getenv("DESPIN_BENCH_TRACE_RUNS")) std::fprintf(stdout, "run console=%d whole %.4f startup %.4f run %.4f stop %.4f\n", console, whole, r.report["startup_s"].get<double>(), r.report["wall_time_s"].get<double>(), r.report["stop_s"].get<double>());
  if (console && !r.report["console"]["console_exited_cleanly"].get<bool>())
    throw std::runtime_error("despin-console did not exit cleanly");
  return {whole, r.report["startup_s"].get<double>(), r.report["wall_time_s"].get<double>(), r.report["stop_s"].get<double>(),
          children_cpu_s() - cpu0, r.report["pulses_per_s"].get<double>()};
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int pairs_wanted() {
  const char* p = std::getenv("DESPIN_BENCH_PAIRS");
  const int n = p ? std::atoi(p) : 7;
  return n > 0 ? n : 7;
}

void BM_ConsoleShareOfRun(benchmark::State& st) {
  const auto which = static_cast<Settings>(st.range(0));
  if (which == kMainJob && main_job_pki_dir().empty()) {
    st.SkipWithError("no PKI for the main job's secure run: run deploy/security/make-pki.sh");
    for (auto _ : st) {
    }
    return;
  }
  const std::vector<scenario::Override> light{{"jitter.angle_1.sigma_urad", "40"}, {"jitter.angle_2.sigma_urad", "40"},
                                              {"run.pulses", "400"}, {"optimiser.map_resolution", "32"},
                                              {"laser.rays_per_pulse", "2000"}, {"optimiser.candidates", "2"}};
  const std::vector<scenario::Override> ref{{"run.pulses", "200"}};
  const std::vector<scenario::Override> main_job{};  // the scenario as quickstart runs it
  const auto scn = scenario::load_scenario(DESPIN_SOURCE_DIR "/deploy/scenarios/dmsp-5d2-f11.pbtxt",
                                           which == kLight ? light : which == kReference ? ref : main_job);
  const auto stop = mission::stop_rule(scn);
  Pairs& p = g_pairs[which];
  for (auto _ : st) {
    for (int k = 0; k < pairs_wanted(); ++k) {
      const bool console_first = k % 2 == 1;  // A B, B A, A B, ...
      const RunFigures first = one_run(scn, stop, console_first, which);
      const RunFigures second = one_run(scn, stop, !console_first, which);
      const RunFigures& with = console_first ? first : second;
      const RunFigures& without = console_first ? second : first;
      p.with.push_back(with);
      p.without.push_back(without);
      p.ratio.push_back(with.whole_s / without.whole_s);
      p.load.push_back(load_average());
    }
  }
  st.counters["median_ratio"] = median(p.ratio);
}

template <class F>
double median_of(const std::vector<RunFigures>& runs, F field) {
  std::vector<double> v;
  for (const auto& r : runs) v.push_back(field(r));
  return median(v);
}

// The 95 % confidence interval of the median of `v` without assuming a distribution: the
// order statistics x_(k), x_(n+1-k) with the largest k for which P(Binomial(n, 1/2) < k) <=
// 2.5 % (n = 15: x_(4)..x_(12), 96.5 %); below 6 values the whole range (no such k).
std::pair<double, double> median_ci95(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const int n = static_cast<int>(v.size());
  double below = 0.0, term = std::pow(0.5, n);  // P(B < k), P(B = k), k = 0
  int k = 0;
  while (k + 1 <= n / 2 && below + term <= 0.025) {
    below += term;
    term *= static_cast<double>(n - k) / static_cast<double>(k + 1);
    ++k;
  }
  if (k == 0) return {v.front(), v.back()};
  return {v[static_cast<size_t>(k - 1)], v[static_cast<size_t>(n - k)]};
}

void print_line(const char* name, const Pairs& p) {
  if (p.ratio.empty()) return;
  const auto [lo, hi] = std::minmax_element(p.ratio.begin(), p.ratio.end());
  const auto [ci_lo, ci_hi] = median_ci95(p.ratio);
  const auto m = [&](auto field) { return std::make_pair(median_of(p.with, field), median_of(p.without, field)); };
  const auto whole = m([](const RunFigures& r) { return r.whole_s; });
  const auto start = m([](const RunFigures& r) { return r.startup_s; });
  const auto run = m([](const RunFigures& r) { return r.run_s; });
  const auto stop = m([](const RunFigures& r) { return r.stop_s; });
  const auto cpu = m([](const RunFigures& r) { return r.children_cpu_s; });
  const auto pps = m([](const RunFigures& r) { return r.pulses_per_s; });
  const auto [load_lo, load_hi] = std::minmax_element(p.load.begin(), p.load.end());
  std::printf(
      "%s: whole-run wall time with / without console: median ratio %.3f (95%% CI %.3f..%.3f, spread %.3f..%.3f, "
      "%zu interleaved pairs; goal <= 1.05) | medians with / without: whole %.2f / %.2f s = startup %.2f / %.2f + START..end %.2f / %.2f + "
      "stop %.2f / %.2f; pulses/s %.0f / %.0f; children's CPU %.2f / %.2f s | load %.1f..%.1f\n",
      name, median(p.ratio), ci_lo, ci_hi, *lo, *hi, p.ratio.size(), whole.first, whole.second, start.first, start.second, run.first,
      run.second, stop.first, stop.second, pps.first, pps.second, cpu.first, cpu.second, *load_lo, *load_hi);
}

}  // namespace

// {settings}: light, the reference ones, the main job; each one iteration of DESPIN_BENCH_PAIRS pairs.
BENCHMARK(BM_ConsoleShareOfRun)->Arg(kLight)->Arg(kReference)->Arg(kMainJob)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

int main(int argc, char** argv) {
  if (std::getenv("DESPIN_DOMAIN_ID") == nullptr) setenv("DESPIN_DOMAIN_ID", "191", 1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_line("light settings (400 pulses, map 32, 2000 rays, 2 candidates)", g_pairs[0]);
  print_line("reference settings (200 pulses, map 128, 8 candidates, 20000 rays)", g_pairs[1]);
  print_line("main job (deploy/quickstart.sh's run: 1 revolution, 380 pulses, secure, recorded)", g_pairs[2]);
  std::fflush(stdout);
  return 0;
}
