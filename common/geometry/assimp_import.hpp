// One guarded assimp import. assimp reports some data it silently repairs only as a log
// warning (glTF: "Some faces had out-of-range indices. Those faces were dropped."); a
// target with a face missing is another target, so such warnings refuse the file here.
#pragma once

#include <string>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

namespace despin::geometry {

// Imports `path` with `flags` into `importer` and returns the scene (owned by `importer`).
// Throws std::runtime_error "<who>: cannot parse: ..." when assimp fails, returns an
// incomplete scene, or logs a warning that it dropped or clamped data.
const aiScene* import_scene(Assimp::Importer& importer, const std::string& path, unsigned flags,
                            const std::string& who);

}  // namespace despin::geometry
