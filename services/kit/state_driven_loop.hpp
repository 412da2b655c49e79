// The run loop of a service that answers each TwinState with one output sample
// (despin-jitter: PointingDisturbance, despin-optimiser: AimCommand): wait for its peers and
// START, then per state call `on_state`, re-send the last output when a new reader matches
// (a late or restarted consumer catches up), and heartbeat until STOP (with `detail()` in the
// heartbeat's detail, when given).
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "dds/reader.hpp"
#include "dds/writer.hpp"
#include "kit/service_shell.hpp"

namespace despin::services {

template <class Out, class OnState>
int run_state_driven(ServiceShell& shell, dds::Reader<despin::TwinState>& state_in,
                     dds::Writer<Out>& out, const std::optional<Out>& last,
                     ServiceCounters& counters, OnState on_state,
                     const std::function<std::string()>& detail = {}) {
  shell.accept_topology_writers(state_in);  // the twin's states only
  counters.rejected.set_who(shell.name());
  if (!shell.wait_until_ready([&] {
        return first_missing({shell.missing_writers(state_in), shell.missing_readers(out)});
      })) {
    return 0;
  }
  if (!shell.wait_for_start(counters)) return 0;
  int last_readers = out.status().matched_readers;
  while (!shell.stopping()) {
    const uint64_t gen = shell.wakeup().generation();
    shell.poll_control();
    const int readers = out.status().matched_readers;
    if (readers > last_readers && last) out.write(*last);  // a late reader
    last_readers = readers;
    bool any = false;
    const auto check = [&](const despin::TwinState& s) { return check_twin_state(s, shell.target_id()); };
    while (auto s = take_valid(state_in, counters.rejected, check)) {
      any = true;
      on_state(*s);
    }
    shell.beat(shell.paused() ? despin::SERVICE_PAUSED : despin::SERVICE_RUNNING, counters, detail ? detail() : "");
    if (!any) shell.wakeup().wait(gen, std::chrono::steady_clock::now() + std::chrono::milliseconds(50));
  }
  shell.beat(despin::SERVICE_STOPPING, counters, detail ? detail() : "", true);
  out.wait_for_acknowledgments(std::chrono::seconds(5));  // the last sample reaches every reader
  return 0;
}

}  // namespace despin::services
