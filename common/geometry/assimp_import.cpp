// Guarded assimp import (see assimp_import.hpp).
#include "geometry/assimp_import.hpp"

#include <assimp/DefaultLogger.hpp>
#include <assimp/LogStream.hpp>

#include <algorithm>
#include <cctype>
#include <mutex>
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
