// Guarded assimp import (see assimp_import.hpp).
#include "geometry/assimp_import.hpp"

#include <assimp/BaseImporter.h>
#include <assimp/DefaultLogger.hpp>
#include <assimp/LogStream.hpp>

#include <algorithm>
#include <cctype>
#include <mutex>
#include <set>
#include <stdexcept>
#include <vector>

namespace despin::geometry {
namespace {

// Collects assimp warnings and errors of one import.
class CollectingStream final : public Assimp::LogStream {
 public:
  void write(const char* message) override { lines.emplace_back(message); }
  std::vector<std::string> lines;
};

// Warnings that mean assimp changed the geometry instead of refusing the file.
bool is_silent_repair(std::string line) {
  std::transform(line.begin(), line.end(), line.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const char* key : {"out-of-range", "out of range", "dropped", "invalid index"})
    if (line.find(key) != std::string::npos) return true;
  return false;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  // "Warn,  T0: text" → "text"
  if (const size_t colon = s.find(": "); colon != std::string::npos && colon < 16) s.erase(0, colon + 2);
  return s;
}

// assimp's logger is one process-wide object: imports that listen to it take turns.
std::mutex& logger_mutex() {
  static std::mutex m;
  return m;
}

std::string lower_extension(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  const size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// assimp reads a file with the one reader that claims its extension. Where several claim it
// (.gltf: the glTF 1 and glTF 2 readers) and none accepts the content, ReadFile goes on to
// guess the format from the content over every reader it has, and a damaged .gltf that holds
// "v " or "f " somewhere is then imported as an OBJ (found by fuzz_mesh_gltf: most of its
// inputs ended in assimp's OBJ reader). A file is read as the format its name says, or refused.
void require_reader_for_extension(Assimp::Importer& importer, const std::string& path,
                                  const std::string& who) {
  const std::string ext = lower_extension(path);
  if (ext.empty()) return;
  std::vector<size_t> claimants;
  for (size_t i = 0; i < importer.GetImporterCount(); ++i) {
    std::set<std::string> extensions;
    importer.GetImporter(i)->GetExtensionList(extensions);
    if (extensions.count(ext) != 0) claimants.push_back(i);
  }
  // One reader: ReadFile uses it and does not guess. None: an extension assimp does not know.
  if (claimants.size() < 2) return;
  std::string names;
  for (const size_t i : claimants) {
    if (importer.GetImporter(i)->CanRead(path, importer.GetIOHandler(), true)) return;
    names += std::string(names.empty() ? "" : ", ") + importer.GetImporterInfo(i)->mName;
  }
  throw std::runtime_error(who + ": cannot parse: not a ." + ext + " file that any of assimp's ." +
                           ext + " readers accepts (" + names + ")");
}

}  // namespace

const aiScene* import_scene(Assimp::Importer& importer, const std::string& path, unsigned flags,
                            const std::string& who) {
  std::lock_guard<std::mutex> lock(logger_mutex());
  // Created once and kept for the process (assimp holds it in a static pointer).
  if (Assimp::DefaultLogger::isNullLogger())
    Assimp::DefaultLogger::create(nullptr, Assimp::Logger::NORMAL, 0);
  CollectingStream stream;
  const unsigned severity = Assimp::Logger::Warn | Assimp::Logger::Err;
  Assimp::DefaultLogger::get()->attachStream(&stream, severity);
  try {
    require_reader_for_extension(importer, path, who);
  } catch (...) {
    Assimp::DefaultLogger::get()->detachStream(&stream, severity);
    throw;
  }
  const aiScene* scene = importer.ReadFile(path, flags);
  Assimp::DefaultLogger::get()->detachStream(&stream, severity);  // ownership stays here

  if (scene == nullptr)
    throw std::runtime_error(who + ": cannot parse: " + importer.GetErrorString());
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr)
    throw std::runtime_error(who + ": cannot parse: assimp returned an incomplete scene");
  for (const std::string& line : stream.lines)
    if (is_silent_repair(line))
      throw std::runtime_error(who + ": cannot use: assimp reports \"" + trimmed(line) +
                               "\" (a target with faces dropped is not the target in the file)");
  return scene;
}

}  // namespace despin::geometry
