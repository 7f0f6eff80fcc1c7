// Mesh files through assimp, and mesh URI resolution.
#include "refinery/mesh_io.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "refinery/error.h"

namespace refinery {

namespace {

void collectTriangles(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                      const Eigen::Vector3d& scale, TriangleMesh& out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = transform * mesh.mVertices[v];
      out.vertices.emplace_back(p.x * scale.x(), p.y * scale.y(), p.z * scale.z());
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines have no volume
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]),
                                 base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    collectTriangles(scene, *node.mChildren[c], transform, scale, out);
}

}  // namespace

std::shared_ptr<TriangleMesh> loadMesh(const std::filesystem::path& file,
                                       const Eigen::Vector3d& scale) {
  if (!std::filesystem::is_regular_file(file))
    throw ModelError(file.string() + ": mesh file not found");
  Assimp::Importer importer;
  // ROS reads robot DAE files without their up-axis rotation (see mesh_io.h).
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Drop what collision checking does not use, so that a missing texture is harmless.
  importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS,
                              aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS |
                                  aiComponent_COLORS | aiComponent_TEXCOORDS |
                                  aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS |
                                  aiComponent_MATERIALS);
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_SortByPType | aiProcess_RemoveComponent);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw ModelError(file.string() + ": cannot read mesh: " + importer.GetErrorString());
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = file.string();
  collectTriangles(*scene, *scene->mRootNode, aiMatrix4x4(), scale, *mesh);
  if (mesh->triangles.empty()) throw ModelError(file.string() + ": mesh has no triangles");
  return mesh;
}

MeshResolution resolveMeshUri(const std::string& uri,
                              const std::vector<std::filesystem::path>& bases) {
  MeshResolution result;
  auto tryFile = [&](const std::filesystem::path& candidate) {
    result.tried.push_back(candidate);
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec)) {
      result.file = candidate.lexically_normal();
      return true;
    }
    return false;
  };
  const std::string package = "package://";
  const std::string file_scheme = "file://";
  if (uri.rfind(package, 0) == 0) {
    const std::string rest = uri.substr(package.size());
    const auto slash = rest.find('/');
    const std::string inside = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
    for (const auto& base : bases) {
      if (tryFile(base / rest)) return result;
      if (!inside.empty() && tryFile(base / inside)) return result;
    }
    return result;
  }
  std::string path = uri;
  if (uri.rfind(file_scheme, 0) == 0) path = uri.substr(file_scheme.size());
  const std::filesystem::path p(path);
  if (p.is_absolute()) {
    tryFile(p);
    return result;
  }
  for (const auto& base : bases)
    if (tryFile(base / p)) return result;
  return result;
}

}  // namespace refinery
