// STL, PLY and glTF through assimp, flattened into SourceSubMesh (see mesh_source.hpp).
#include "geometry/mesh_source.hpp"

#include "geometry/assimp_import.hpp"

#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <utility>

namespace despin::geometry {
namespace {

// Flattens the node hierarchy: each mesh instance with its accumulated transform.
void collect_instances(const aiNode* node, const aiMatrix4x4& parent,
                       std::vector<std::pair<unsigned, aiMatrix4x4>>& out) {
  const aiMatrix4x4 world = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) out.emplace_back(node->mMeshes[i], world);
  for (unsigned i = 0; i < node->mNumChildren; ++i)
    collect_instances(node->mChildren[i], world, out);
}

}  // namespace

std::vector<SourceSubMesh> read_with_assimp(const std::string& path, const std::string& who) {
  // Triangulate splits polygons; JoinIdenticalVertices gives shared indices. Deliberately NOT
  // FindDegenerates / FindInvalidData / GenNormals: those would drop or alter exactly the faces
  // and values our own checks must see.
  const ImportedScene scene(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices, who);
  std::vector<std::pair<unsigned, aiMatrix4x4>> instances;
  collect_instances(scene->mRootNode, aiMatrix4x4(), instances);

  std::vector<SourceSubMesh> out;
  for (const auto& [mesh_index, m] : instances) {
    const aiMesh* am = scene->mMeshes[mesh_index];
    SourceSubMesh s;
    s.name = am->mName.length > 0 ? am->mName.C_Str() : std::to_string(mesh_index);
    if (am->mMaterialIndex < scene->mNumMaterials) {
      aiString name;
      if (scene->mMaterials[am->mMaterialIndex]->Get(AI_MATKEY_NAME, name) == AI_SUCCESS)
        s.material = name.C_Str();
    }
    if (s.material == AI_DEFAULT_MATERIAL_NAME) s.material.clear();  // assimp's filler
    s.linear << m.a1, m.a2, m.a3, m.b1, m.b2, m.b3, m.c1, m.c2, m.c3;
    s.translation = Vec3(m.a4, m.b4, m.c4);
    s.positions.reserve(am->mNumVertices);
    for (unsigned v = 0; v < am->mNumVertices; ++v)
      s.positions.emplace_back(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z);
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points/lines left by Triangulate
      s.triangles.push_back({face.mIndices[0], face.mIndices[1], face.mIndices[2]});
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace despin::geometry
