// Our own structural check of a PLY file, run before assimp sees it. assimp 5.2's PLY reader
// hangs on several malformed headers and aborts (ai_assert in TriangulateProcess) on truncated
// bodies, so despin validates the header grammar, every element count against the file size,
// and walks the body (binary: byte sizes; ASCII: token counts), including every face's
// vertex indices against the vertex count. Only a file that passes is handed to assimp.
#pragma once

#include <string>

namespace despin::geometry {

// Largest PLY header accepted (bytes up to and including "end_header").
inline constexpr std::size_t kMaxPlyHeaderBytes = 64 * 1024;
// Largest number of vertex indices in one face of a PLY file.
inline constexpr long long kMaxPlyFaceIndices = 1024;

// True when `path` names a PLY file: the extension is .ply (any case) or it starts with "ply".
bool looks_like_ply(const std::string& path);

// Throws std::runtime_error "mesh '<path>': PLY <where>: <problem>" on the first problem.
void check_ply_file(const std::string& path);

}  // namespace despin::geometry
