// What despin-console costs a distributed lockstep run: the same 400-pulse DMSP run (light
// settings: map 32, 2000 rays, 2 candidates; jitter 40 µrad) without and with a console
// taking part (--console: the services also wait for its readers, it takes every sample as
// raw CDR and keeps the history), alternated in the same process. Figure of merit: the
// ratio of their pulses/s, printed at the end (goal: the console costs <= 5 %, ratio >= 0.95).
// No WebSocket client is connected (bench_console measures forwarding to one).
// Needs DESPIN_DOMAIN_ID (default 191 here) and the loopback profile (set by default).
#include <arpa/inet.h>
#include <benchmark/benchmark.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "distributed_run.hpp"
#include "mission/runs/inproc_run.hpp"
#include "scenario/scenario_loader.hpp"

namespace {
using namespace despin;
double g_pps_sum[2] = {0, 0}, g_runs[2] = {0, 0};  // over every repetition of each case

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
  const auto scn = scenario::load_scenario(DESPIN_SOURCE_DIR "/deploy/scenarios/dmsp-5d2-f11.pbtxt",
                                           {{"jitter.angle_1.sigma_urad", "40"}, {"jitter.angle_2.sigma_urad", "40"},
                                            {"run.pulses", "400"}, {"optimiser.map_resolution", "32"},
                                            {"laser.rays_per_pulse", "2000"}, {"optimiser.candidates", "2"}});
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
    g_runs[console] += 1;
  }
  g_pps_sum[console] += pps;
  st.counters["pulses_per_s"] = pps / static_cast<double>(st.iterations());
}

}  // namespace

BENCHMARK(BM_DistributedRun)->Arg(0)->Arg(1)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

int main(int argc, char** argv) {
  if (std::getenv("DESPIN_DOMAIN_ID") == nullptr) setenv("DESPIN_DOMAIN_ID", "191", 1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (g_runs[0] > 0 && g_runs[1] > 0) {
    const double with = g_pps_sum[1] / g_runs[1], without = g_pps_sum[0] / g_runs[0];
    std::cout << "with console / without: mean pulses/s = " << with << " / " << without << " = " << with / without
              << " (goal >= 0.95)" << std::endl;
  }
  return 0;
}
