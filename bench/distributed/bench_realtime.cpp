// bench/distributed, real time: the DMSP pulse cycle at 100 Hz in realtime pacing for 60 s
// (6000 pulses, light settings as bench_distributed's arg 0, jitter 40 µrad), recording on,
// the services under SCHED_FIFO 20 as on a rig. Arg 0: one host (loopback); arg 1: split over
// the two test hosts (tracer and recorder on the ground host; needs DESPIN_HOSTS_FILE, i.e. run
// inside deploy/hosts/netns-hosts.sh run, else skipped; one profile file per process, so run
// /0 and /1 as two invocations: --benchmark_filter=BM_Realtime100Hz/0, then inside the rig
// --benchmark_filter=BM_Realtime100Hz/1). Counters: deadline misses (goal 0) and
// the p50/p99/max of state-to-result (goal p99 < 5 ms); the baselines of the same run are the
// 10 ms slot (p99 / slot is printed, and split / one-host p99 when both ran) and the machine's
// own wakeup latency, measured beside the run by the latency probe (despin run --latency-probe,
// services/supervisor/machine_latency.hpp): probe_max_ms, probe_over_5ms / _10ms (stalls of
// a SCHED_FIFO 21 thread per CPU sleeping 1 ms, one level above the services), and the misses
// split into misses_coincident (the slot overlaps a machine stall), misses_contention (a CPU
// held by another real-time process at the services' priority: another engineer's run) and
// misses_own (the software's own; goal 0). Each stall and the misses' classes are printed after the table.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <benchmark/benchmark.h>

#include "distributed_run.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

using namespace despin;

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

double g_p99_ms[2] = {0.0, 0.0};
nlohmann::json g_probe[2];  // machine_latency of each run, printed at the end

void BM_Realtime100Hz(benchmark::State& st) {
  const int split = static_cast<int>(st.range(0));
  services::DistributedOptions opt;
  opt.service_dir = DESPIN_BIN_DIR;
  opt.rt_priority = 20;
  opt.latency_probe = true;
  if (split) {
    const char* rig = std::getenv("DESPIN_HOSTS_FILE");
    if (rig == nullptr) {
      st.SkipWithError("split: run inside deploy/hosts/netns-hosts.sh run (DESPIN_HOSTS_FILE unset)");
      return;
    }
    opt.hosts_file = rig;
    opt.place = {"despin-tracer=ground"};
  }
  const auto dir = std::filesystem::temp_directory_path() / ("despin-bench-rt-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  opt.record_path = (dir / "run.mcap").string();
  const std::vector<scenario::Override> ov{
      {"optimiser.map_resolution", "32"}, {"laser.rays_per_pulse", "2000"}, {"optimiser.candidates", "2"},
      {"jitter.angle_1.sigma_urad", "40"}, {"jitter.angle_2.sigma_urad", "40"}, {"laser.rep_rate_hz", "100"},
      {"run.pacing", "PACING_REALTIME"}, {"run.duration_s", "60"}};
  const auto scn = scenario::load_scenario(DESPIN_SOURCE_DIR "/deploy/scenarios/dmsp-5d2-f11.pbtxt", ov);
  const auto stop = mission::stop_rule(scn);
  for (auto _ : st) {
    nlohmann::json r;
    try {
      r = services::run_distributed(scn, stop, opt).report;
    } catch (const std::exception& e) {
      st.SkipWithError(e.what());
      break;
    }
    const auto& lat = r["latency_ms"]["state_to_result"];
    st.counters["pulses"] = r["pulses"].get<double>();
    st.counters["deadline_misses"] = r["deadline_misses"].get<double>();
    st.counters["p50_ms"] = lat["p50_ms"].get<double>();
    st.counters["p99_ms"] = g_p99_ms[split] = lat["p99_ms"].get<double>();
    st.counters["max_ms"] = lat["max_ms"].get<double>();
    st.counters["p99_per_slot"] = g_p99_ms[split] / 10.0;
    const auto& m = r["machine_latency"];
    st.counters["misses_coincident"] = m["misses_coincident"].get<double>();
    st.counters["misses_contention"] = m["misses_contention"].get<double>();
    st.counters["misses_own"] = m["misses_own"].get<double>();
    st.counters["probe_max_ms"] = m["max_ms"].get<double>();
    st.counters["probe_over_5ms"] = m["stalls_over_5ms"].get<double>();
    st.counters["probe_over_10ms"] = m["stalls_over_10ms"].get<double>();
    g_probe[split] = m;
  }
  std::filesystem::remove_all(dir);
}

struct PrintRatio {
  ~PrintRatio() {
    for (int split = 0; split < 2; ++split) {
      if (g_probe[split].is_null()) continue;
      const auto& m = g_probe[split];
      std::cout << "100 Hz " << (split ? "split" : "one host") << ": deadline misses " << m["misses"] << " = "
                << m["misses_coincident"] << " coincident with a machine stall + " << m["misses_contention"]
                << " contention with other real-time processes " << m["other_rt_processes"].dump() << " + "
                << m["misses_own"]
                << " the software's own; load " << load_average() << "; stalls' t_s from CLOCK_MONOTONIC "
                << m["start_monotonic_s"] << " s\n";
      for (const auto& c : m["cpus"])
        std::cout << "  probe cpu " << c["cpu"] << ": max " << c["max_late_ms"] << " ms, mean " << c["mean_late_us"]
                  << " us, > 2 / 5 / 10 ms: " << c["over_2ms"] << " / " << c["over_5ms"] << " / " << c["over_10ms"]
                  << (c["priority_applied"].get<bool>() ? "" : " (SCHED_FIFO not applied)") << "\n";
      for (const auto& o : m["own_misses"]) std::cout << "  own miss " << o.dump() << "\n";
      for (const auto& s : m["stalls"])
        std::cout << "  stall cpu " << s["cpu"] << " at " << s["t_s"] << " s: " << s["late_ms"] << " ms\n";
    }
    if (g_p99_ms[0] > 0 && g_p99_ms[1] > 0)
      std::cout << "100 Hz p99 state-to-result: split / one host = " << g_p99_ms[1] << " / " << g_p99_ms[0]
                << " ms = " << g_p99_ms[1] / g_p99_ms[0] << std::endl;
  }
} g_print_ratio;

}  // namespace

BENCHMARK(BM_Realtime100Hz)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
