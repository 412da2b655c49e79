// Structural check of a glTF 2 file (.gltf JSON or .glb) before assimp 5.2 reads it. assimp's
// glTF 2 reader trusts the file: a primitive without POSITION was a null read, a triangle strip
// of fewer than 3 vertices a 64 GiB allocation (found by fuzz/fuzz_mesh_gltf). Every field it
// follows is checked here against the glTF 2.0 specification: references in range, every
// accessor inside its bufferView and buffer, every buffer inside the bytes the file (GLB BIN
// chunk, data URI or external file) really holds, one object per key, bounded nesting.
#pragma once

#include <string>

namespace despin::geometry {

// True for a path ending in .gltf or .glb (any case).
bool is_gltf_path(const std::string& path);

// Throws std::runtime_error "<who>: glTF <field>: <problem> (<allowed range>)" for the first
// problem found; returns when assimp may read the file.
void check_gltf_file(const std::string& path, const std::string& who);

}  // namespace despin::geometry
