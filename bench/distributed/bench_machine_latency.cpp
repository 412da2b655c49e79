// bench/distributed, the machine alone: the latency probe of the 100 Hz runs
// (common/realtime/latency_probe.hpp) for 60 s with nothing of despin running — one SCHED_FIFO
// 21 thread per CPU (as beside the runs: one above the services' 20), mlocked, sleeping to absolute CLOCK_MONOTONIC times 1 ms apart. Its
// figures are the floor under BM_Realtime100Hz: a stall of this host longer than the 10 ms slot
// is a deadline miss that no process design removes (docs/hil.md, "100 Hz real time").
// Counters per CPU: max wakeup latency, mean, wakeups later than 2 / 5 / 10 ms.
#include <sys/mman.h>

#include <iomanip>
#include <iostream>
#include <thread>

#include <benchmark/benchmark.h>

#include "realtime/latency_probe.hpp"

namespace {

void BM_MachineLatency(benchmark::State& st) {
  mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT);
  std::cout << std::fixed << std::setprecision(3);
  for (auto _ : st) {
    despin::realtime::ProbeOptions o;
    o.priority = 21;
    despin::realtime::LatencyProbe probe(o);
    std::this_thread::sleep_for(std::chrono::seconds(st.range(0)));
    for (const auto& c : probe.stop()) {
      const std::string p = "cpu" + std::to_string(c.cpu) + "_";
      st.counters[p + "max_ms"] = c.max_late_ms;
      st.counters[p + "mean_us"] = c.mean_late_us;
      st.counters[p + "over_5ms"] = static_cast<double>(c.over_5ms);
      st.counters[p + "over_10ms"] = static_cast<double>(c.over_10ms);
      if (!c.priority_applied) st.SetLabel("SCHED_FIFO not applied (needs CAP_SYS_NICE)");
      for (const auto& s : c.stalls)
        if (s.late_ns > 5'000'000)
          std::cout << "  stall cpu " << s.cpu << " at CLOCK_MONOTONIC " << s.due_ns * 1e-9 << " s: " << s.late_ns * 1e-6
                    << " ms\n";
    }
  }
}

}  // namespace

BENCHMARK(BM_MachineLatency)->Arg(60)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
