// bench/distributed: the cost of running the pulse cycle as five processes over Fast DDS.
//
// BM_Inproc / BM_Distributed: the same DMSP scenario (arg 0: light, map 32, 2000 rays, 2
// candidates; arg 1: the reference settings; jitter 40 µrad) run in-process and distributed
// lockstep; the figure of merit is their ratio of pulses/s (goal >= 0.8), printed at the end. BM_Distributed also reports the supervisor's
// per-stage latencies. BM_PingPong<T>: a bare Fast DDS round trip of one sample of each
// pulse-cycle type to an echo process (this binary re-executed with --echo-peer), the same
// profile and transport; one hop = half the round trip, the baseline for the stage latencies.
//
// Needs DESPIN_DOMAIN_ID (default 190 here) and the loopback profile (set by default).
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include <signal.h>

#include <thread>

#include "child_process.hpp"
#include "dds/participant.hpp"
#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "kit/stop_signals.hpp"
#include "distributed_run.hpp"
#include "mission/runs/inproc_run.hpp"
#include "scenario/scenario_loader.hpp"
#include "latency_stats.hpp"

namespace {

using namespace despin;
using Clock = std::chrono::steady_clock;

constexpr uint64_t kPulses = 400;
// Index 0: the light test settings; 1: the reference DMSP settings (128² map, 20k rays,
// 8 candidates), where a pulse costs milliseconds and the DDS hops matter less.
double g_inproc_pps[2] = {0.0, 0.0}, g_distributed_pps[2] = {0.0, 0.0};

scenario::LoadedScenario bench_scenario(bool reference) {
  std::vector<scenario::Override> ov{{"jitter.angle_1.sigma_urad", "40"},
                                     {"jitter.angle_2.sigma_urad", "40"},
                                     {"run.pulses", std::to_string(kPulses)}};
  if (!reference) {
    ov.push_back({"optimiser.map_resolution", "32"});
    ov.push_back({"laser.rays_per_pulse", "2000"});
    ov.push_back({"optimiser.candidates", "2"});
  }
  return scenario::load_scenario(DESPIN_SOURCE_DIR "/deploy/scenarios/dmsp-5d2-f11.pbtxt", ov);
}

void BM_Inproc(benchmark::State& st) {
  const int v = static_cast<int>(st.range(0));
  const auto scn = bench_scenario(v == 1);
  const mission::TargetModel model(scn);
  const auto stop = mission::stop_rule(scn);
  for (auto _ : st) {
    const auto t0 = Clock::now();
    auto r = mission::run_inproc(scn, model, stop, scn.proto.run().seed());
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    benchmark::DoNotOptimize(r.records.data());
    g_inproc_pps[v] = static_cast<double>(r.records.size()) / s;
  }
  st.counters["pulses_per_s"] = g_inproc_pps[v];
}

void BM_Distributed(benchmark::State& st) {
  const int v = static_cast<int>(st.range(0));
  const auto scn = bench_scenario(v == 1);
  const auto stop = mission::stop_rule(scn);
  services::DistributedOptions opt;
  opt.service_dir = DESPIN_BIN_DIR;
  for (auto _ : st) {
    auto r = services::run_distributed(scn, stop, opt);
    g_distributed_pps[v] = r.report["pulses_per_s"].get<double>();  // START to end_of_run
    for (const char* stage : {"state_to_disturbance", "state_to_aim", "inputs_to_result", "state_to_result"}) {
      st.counters[std::string(stage) + "_p50_ms"] = r.report["latency_ms"][stage]["p50_ms"].get<double>();
    }
  }
  st.counters["pulses_per_s"] = g_distributed_pps[v];
}

// Echo peer: takes T on "despin.bench.ping.<T>", writes it back on "despin.bench.pong.<T>".
template <class T>
int echo(const std::string& name) {
  services::Wakeup wakeup;
  services::StopSignals signals([&](int) { wakeup.request_stop(); });
  dds::Participant p(dds::ParticipantOptions{});
  dds::Reader<T> in(p, "despin.bench.ping." + name);
  dds::Writer<T> out(p, "despin.bench.pong." + name);
  while (!wakeup.stop_requested()) {
    if (auto s = in.take(std::chrono::milliseconds(100))) out.write(*s);
  }
  return 0;
}

template <class T>
void BM_PingPong(benchmark::State& st, const std::string& name) {
  dds::Participant p(dds::ParticipantOptions{});
  dds::Writer<T> out(p, "despin.bench.ping." + name);
  dds::Reader<T> in(p, "despin.bench.pong." + name);
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) { st.SkipWithError("readlink /proc/self/exe"); return; }
  self[n] = '\0';
  services::ChildProcess peer("echo-peer", self, {"--echo-peer", name});
  if (!out.wait_for_readers(1, std::chrono::seconds(20)) || !in.wait_for_writers(1, std::chrono::seconds(20))) {
    st.SkipWithError("echo peer not matched");
    return;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // both directions matched
  T sample;
  std::vector<double> one_way_ms;
  uint64_t seq = 0;
  for (auto _ : st) {
    sample.seq(++seq);
    const auto t0 = Clock::now();
    out.write(sample);
    std::optional<T> back;
    while (!(back = in.take(std::chrono::seconds(5))) || back->seq() != seq) {
      if (!back) { st.SkipWithError("echo lost"); return; }
    }
    one_way_ms.push_back(0.5e3 * std::chrono::duration<double>(Clock::now() - t0).count());
  }
  const auto f = services::latency_figures(one_way_ms);
  st.counters["hop_p50_ms"] = f.p50_ms;
  st.counters["hop_p99_ms"] = f.p99_ms;
  peer.signal(SIGTERM);
  peer.wait_exit(std::chrono::seconds(3));
}

}  // namespace

BENCHMARK(BM_Inproc)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_Distributed)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
void BM_PingPong_TwinState(benchmark::State& st) { BM_PingPong<despin::TwinState>(st, "TwinState"); }
void BM_PingPong_PointingDisturbance(benchmark::State& st) {
  BM_PingPong<despin::PointingDisturbance>(st, "PointingDisturbance");
}
void BM_PingPong_AimCommand(benchmark::State& st) { BM_PingPong<despin::AimCommand>(st, "AimCommand"); }
void BM_PingPong_PulseResult(benchmark::State& st) { BM_PingPong<despin::PulseResult>(st, "PulseResult"); }
BENCHMARK(BM_PingPong_TwinState)->Iterations(2000);
BENCHMARK(BM_PingPong_PointingDisturbance)->Iterations(2000);
BENCHMARK(BM_PingPong_AimCommand)->Iterations(2000);
BENCHMARK(BM_PingPong_PulseResult)->Iterations(2000);

void print_security_ratios();  // bench_security.cpp

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--echo-peer") {
    const std::string t = argv[2];
    if (t == "TwinState") return echo<despin::TwinState>(t);
    if (t == "PointingDisturbance") return echo<despin::PointingDisturbance>(t);
    if (t == "AimCommand") return echo<despin::AimCommand>(t);
    if (t == "PulseResult") return echo<despin::PulseResult>(t);
    return 2;
  }
  if (std::getenv("DESPIN_DOMAIN_ID") == nullptr) setenv("DESPIN_DOMAIN_ID", "190", 1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const char* names[2] = {"light settings", "reference settings"};
  for (int v = 0; v < 2; ++v) {
    if (g_inproc_pps[v] > 0 && g_distributed_pps[v] > 0) {
      std::cout << names[v] << ": distributed / in-process pulses/s = " << g_distributed_pps[v] << " / "
                << g_inproc_pps[v] << " = " << g_distributed_pps[v] / g_inproc_pps[v] << " (goal >= 0.8)"
                << std::endl;
    }
  }
  print_security_ratios();
  return 0;
}
