// One guarded assimp import. assimp reports some data it silently repairs only as a log
// warning (glTF: "Some faces had out-of-range indices. Those faces were dropped."); a
// target with a face missing is another target, so such warnings refuse the file here.
#pragma once

#include <string>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

namespace despin::geometry {

// Imports `path` with `flags` into `importer` and returns the scene (owned by `importer`
// until its next import or FreeScene()). Throws std::runtime_error "<who>: cannot parse: ..."
// when assimp fails, returns an incomplete scene, or logs a warning that it dropped or clamped
// data. assimp's process-wide logger is created on the first import and kept (creating and
// destroying it per import cost more than some imports).
const aiScene* import_scene(Assimp::Importer& importer, const std::string& path, unsigned flags,
                            const std::string& who);

// One import with an importer of its own, released (with its scene) at the end of the scope.
// Deliberately not one importer reused across imports: fuzzing showed a reused importer
// corrupting the heap after some malformed PLY inputs (an ASan allocator check failed in a
// later free), and despin imports one mesh per process anyway.
class ImportedScene {
 public:
  ImportedScene(const std::string& path, unsigned flags, const std::string& who)
      : scene_(import_scene(importer_, path, flags, who)) {}
  const aiScene* operator->() const { return scene_; }
  const aiScene& operator*() const { return *scene_; }

 private:
  Assimp::Importer importer_;  // owns scene_
  const aiScene* scene_;
};

}  // namespace despin::geometry
