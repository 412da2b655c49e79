// What happens between the optimiser's command and the target: the beam-steering model
// (bias, resolution, slew, field of regard) and the fired beam (defocused by a range error),
// then the trace. One class, so the in-process run and despin-tracer fire identically.
#pragma once

#include <memory>
#include <optional>

#include "mission/cores/beam_steering.hpp"
#include "mission/cores/target_model.hpp"
#include "mission/cores/twin_core.hpp"

namespace despin::mission {

// The tracer input of one pulse: twin state + (fired) aim + disturbance.
trace::PulseInput pulse_input(const TwinState& state, const optimise::AimDecision& aim,
                              const trace::Disturbance& dist, const Vec3& laser_position_N_m);

class FiringChain {
 public:
  // Keeps references to scn and model: both must outlive the chain.
  FiringChain(const scenario::LoadedScenario& scn, const TargetModel& model);
  void reset();  // mirror back at the boresight
  // Steers the commanded aim and fires pulse `state.seq`; nullopt when the pulse is held
  // (by the optimiser or the field of regard). Call once per pulse, in seq order (the
  // steering mirror has state).
  std::optional<trace::PulseOutput> fire(const TwinState& state,
                                         const optimise::AimDecision& commanded,
                                         const trace::Disturbance& dist);

 private:
  BeamSteering steering_;
  std::unique_ptr<trace::AblationTracer> defocused_;  // only with a range error
  const trace::AblationTracer* tracer_;
  Vec3 laser_position_N_m_;
};

}  // namespace despin::mission
