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

// The calling thread's importer, built once: an Assimp::Importer registers every format
// reader and post-processing step on construction, which dominates the import of a small
// mesh. Callers free its scene when done (ImportedScene below does).
Assimp::Importer& thread_importer();

// Frees the thread importer's scene at the end of a scope, also when a check throws.
class ImportedScene {
 public:
  ImportedScene(const std::string& path, unsigned flags, const std::string& who)
      : importer_(thread_importer()), scene_(import_scene(importer_, path, flags, who)) {}
  ~ImportedScene() { importer_.FreeScene(); }
  ImportedScene(const ImportedScene&) = delete;
  ImportedScene& operator=(const ImportedScene&) = delete;
  const aiScene* operator->() const { return scene_; }
  const aiScene& operator*() const { return *scene_; }

 private:
  Assimp::Importer& importer_;
  const aiScene* scene_;
};

}  // namespace despin::geometry
