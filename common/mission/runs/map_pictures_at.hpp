// Merit-map pictures (paper Figs. 2, 6, 8) at chosen pulses of a run: OUT/maps/<seq>_<map>.png
// for the merit (and the filtered merit in robust mode) and the ΔL_x, ΔL_y, ΔL_z maps, with
// the earlier pulses' aim points overlaid and the current aim as a red cross.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "optimise/aim_optimiser.hpp"

namespace despin::mission {

struct MapPictureRequest {
  std::vector<uint64_t> seqs;
  std::string dir;
};

// Writes the pictures of `maps` for pulse `seq` (used by run_inproc and the services).
void write_map_pictures(const optimise::MeritMaps& maps, bool robust, uint64_t seq,
                        const std::vector<Vec3>& earlier_aims_B_m,
                        const optimise::AimDecision& aim, const std::string& dir);

}  // namespace despin::mission
