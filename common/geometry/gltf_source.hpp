// The bytes of a glTF 2 file as assimp will see them: the JSON text (the whole .gltf, or the
// JSON chunk of a .glb) and how many bytes each buffer's source really holds (the GLB BIN
// chunk, a base64 data URI, an external file next to the .gltf). Part of gltf_check.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace despin::geometry::gltf {

struct Container {
  std::string json;                        // the JSON text
  std::optional<uint64_t> bin_chunk_bytes; // .glb with a BIN chunk: its length
  std::string directory;                   // where relative URIs are resolved
};

// Reads `path` (.gltf or .glb by extension). Throws std::runtime_error "<who>: glTF ...": a
// GLB header or chunk that does not fit the file, a file larger than 256 MiB.
Container read_container(const std::string& path, const std::string& who);

// Bytes a buffer's `uri` provides: the decoded size of a base64 data URI, or the size of the
// regular file it names. Throws with `field` (e.g. "buffers[0].uri") for any other URI.
uint64_t uri_bytes(const Container& c, const std::string& uri, const std::string& field,
                   const std::string& who);

[[noreturn]] void fail(const std::string& who, const std::string& field, const std::string& what);

}  // namespace despin::geometry::gltf
