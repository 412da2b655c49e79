// Why a whole de-spin ends inside a pulse (docs/forecast.md, "Stops"): thrown where the run cannot
// go on at once — a response-model cell that is being built when Ctrl-C arrives (the cell is
// abandoned, never stored), or a cell the run's cell limit does not allow — and caught by
// run_until_capture, which ends the run before that pulse with the reason as its stop_reason.
#pragma once

#include <stdexcept>
#include <string>

namespace despin::mission {

class RunStopped : public std::runtime_error {
 public:
  // reason: "interrupted" (the run is incomplete) or "cell_limit" (a stop of the run's own rules).
  RunStopped(std::string reason, const std::string& what) : std::runtime_error(what), reason_(std::move(reason)) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

}  // namespace despin::mission
