// What despin-console costs a distributed lockstep run: the same DMSP run without and with a
// console taking part (--console: the services also wait for its readers, it takes every
// sample as raw CDR, derives the Foxglove channels and keeps the history), alternated in the
// same process, at two settings: light (400 pulses, map 32, 2000 rays, 2 candidates, jitter
// 40 µrad: DDS traffic is most of a pulse, the worst case) and the main job's reference DMSP
// settings (200 pulses). Figure of merit: the ratio of their pulses/s per settings, printed
// at the end (goal: the console costs <= 5 %, ratio >= 0.95).
// No WebSocket client is connected (bench_console measures forwarding to one).
// Needs DESPIN_DOMAIN_ID (default 191 here) and the loopback profile (set by default).
#include <arpa/inet.h>
#include <benchmark/benchmark.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <vector>

#include "distributed_run.hpp"
#include "mission/runs/inproc_run.hpp"
#include "scenario/scenario_loader.hpp"

namespace {
using namespace despin;
// [settings][console], over every repetition of each case; settings 0 = light, 1 = reference.
double g_pps_sum[2][2] = {{0, 0}, {0, 0}}, g_runs[2][2] = {{0, 0}, {0, 0}};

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

void BM_DistributedRun(benchmark::State& st) {
  const bool console = st.range(0) == 1;
  // Light settings: the pulse cycle is cheap, so DDS traffic is most of a pulse (the worst case
  // for what the console costs). Reference: the main job's DMSP settings, 200 pulses.
  const bool reference = st.range(1) == 1;
  const std::vector<scenario::Override> light{{"jitter.angle_1.sigma_urad", "40"}, {"jitter.angle_2.sigma_urad", "40"},
                                              {"run.pulses", "400"}, {"optimiser.map_resolution", "32"},
                                              {"laser.rays_per_pulse", "2000"}, {"optimiser.candidates", "2"}};
  const std::vector<scenario::Override> ref{{"run.pulses", "200"}};
  const auto scn = scenario::load_scenario(DESPIN_SOURCE_DIR "/deploy/scenarios/dmsp-5d2-f11.pbtxt",
                                           reference ? ref : light);
  const auto stop = mission::stop_rule(scn);
  services::DistributedOptions opt;
  opt.service_dir = DESPIN_BIN_DIR;
  opt.console = console;
  opt.console_port = free_port();
  opt.console_counters_path = "/tmp/despin_bench_console_" + std::to_string(::getpid()) + ".json";
  double pps = 0;
  for (auto _ : st) {
    auto r = services::run_distributed(scn, stop, opt);
    pps += r.report["pulses_per_s"].get<double>();  // START to end_of_run
    g_runs[reference][console] += 1;
  }
  g_pps_sum[reference][console] += pps;
  st.counters["pulses_per_s"] = pps / static_cast<double>(st.iterations());
}

}  // namespace

// {console, settings}: without and with alternated, light settings then the reference ones.
BENCHMARK(BM_DistributedRun)
    ->Args({0, 0})->Args({1, 0})->Args({0, 0})->Args({1, 0})
    ->Args({0, 1})->Args({1, 1})->Args({0, 1})->Args({1, 1})
    ->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

int main(int argc, char** argv) {
  if (std::getenv("DESPIN_DOMAIN_ID") == nullptr) setenv("DESPIN_DOMAIN_ID", "191", 1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (int k = 0; k < 2; ++k) {
    if (g_runs[k][0] == 0 || g_runs[k][1] == 0) continue;
    const double with = g_pps_sum[k][1] / g_runs[k][1], without = g_pps_sum[k][0] / g_runs[k][0];
    std::cout << (k ? "reference settings" : "light settings") << ": with console / without: mean pulses/s = " << with
              << " / " << without << " = " << with / without << " (goal >= 0.95)" << std::endl;
  }
  return 0;
}
