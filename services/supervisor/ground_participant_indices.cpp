#include "ground_participant_indices.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "cyclone/participant_index_env.hpp"

namespace despin::services {

void bound_ground_participant_indices(const scenario::LoadedScenario& scn, const DistributedOptions& options) {
  constexpr int kMargin = 6;
  const int ours = 1 + static_cast<int>(services_for(scn).size()) + (options.record_path.empty() ? 0 : 1) +
                   (options.console ? 1 : 0);
  const int max_index = std::min(ours - 1 + kMargin, ground::kParticipantIndexMaxLimit);
  ::setenv(ground::kParticipantIndexMaxEnv, std::to_string(max_index).c_str(), 1);
}

}  // namespace despin::services
