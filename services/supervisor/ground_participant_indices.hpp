// DESPIN_PARTICIPANT_INDEX_MAX for the run's Cyclone children (docs/dds.md, "Ground discovery").
#pragma once

#include "distributed_run.hpp"

namespace despin::services {

// Sets it to the most of our participants on one host (us, the services, the recorder, the
// console) - 1 + a margin of 6 (what else may join the domain there: a second console, a test's
// peer), at most ground::kParticipantIndexMaxLimit.
void bound_ground_participant_indices(const scenario::LoadedScenario& scn, const DistributedOptions& options);

}  // namespace despin::services
