// Mesh import through assimp.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>

#include "mesh_precheck.hpp"
#include "solvo/error.hpp"
#include "solvo/geometry/mesh.hpp"

namespace solvo::geometry {

TriangleMesh read_mesh(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path + ": no such mesh file");
  if (!std::ifstream(path).good()) throw Error(path + ": cannot be read");
  detail::precheck_mesh_file(path);  // what assimp would trust blindly
  Assimp::Importer importer;
  // No post-processing that could reorder or reorient faces: triangulate polygons, apply
  // node transforms, drop points and lines. The imported data are validated (indices in
  // range, counts consistent) before any of these steps runs.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  // A file without meshes is an error below, not a stand-in mesh of its node skeleton.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                  aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode)
    throw Error(path + ": not a mesh assimp can read (" + importer.GetErrorString() + ")");

  TriangleMesh mesh;
  std::map<std::tuple<double, double, double>, int> index;  // weld equal positions
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    std::vector<int> map(in->mNumVertices);
    for (unsigned v = 0; v < in->mNumVertices; ++v) {
      const aiVector3D& p = in->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw Error(path + ": vertex " + std::to_string(v) + " is not finite (NaN or infinity)");
      const auto key = std::make_tuple(double(p.x), double(p.y), double(p.z));
      auto [it, added] = index.emplace(key, int(mesh.vertices.size()));
      if (added) mesh.vertices.push_back({p.x, p.y, p.z});
      map[v] = it->second;
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.faces.push_back({map[face.mIndices[0]], map[face.mIndices[1]], map[face.mIndices[2]]});
    }
  }
  if (mesh.faces.empty()) throw Error(path + ": the file holds no triangles");
  return mesh;
}

}  // namespace solvo::geometry
