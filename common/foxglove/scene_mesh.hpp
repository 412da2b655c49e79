// The 3D view's scene of an announced scenario (ScenarioAnnouncement's text): the target mesh
// in B placed as the cores place it (mission/cores/target_model.hpp: origin at the centre of
// mass), its material names, and the laser's position in N. The loader the console and the
// recorder give to DerivedChannels (derived_channels.hpp).
#pragma once

#include <string>

#include "foxglove/foxglove_messages.hpp"

namespace despin::foxglove {

// Throws std::runtime_error with the scenario loader's or the mesh loader's message.
SceneMesh scene_mesh_from_scenario_text(const std::string& scenario_text);

}  // namespace despin::foxglove
