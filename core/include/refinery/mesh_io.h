#pragma once
/// @file
/// Reading triangle meshes (STL, DAE, OBJ and whatever else assimp reads) and resolving the
/// mesh URIs of robot and scene files.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "refinery/geometry.h"

namespace refinery {

/// Reads every triangle of a mesh file, with its node transforms applied and each vertex
/// scaled by `scale`. COLLADA up-axis declarations are ignored on purpose: robot DAE files
/// (e.g. the PR2's) say Y_UP while their geometry is Z-up in metres, as ROS reads them.
/// Throws ModelError naming the file when it cannot be read or holds no triangles.
std::shared_ptr<TriangleMesh> loadMesh(const std::filesystem::path& file,
                                       const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

/// The folders a URI is tried against, and the files that were tried, for messages.
struct MeshResolution {
  std::filesystem::path file;                ///< empty when nothing exists
  std::vector<std::filesystem::path> tried;  ///< every candidate looked at, in order
};

/// Resolves "package://pkg/rest", "file:///abs", absolute and relative URIs. Relative paths
/// and package URIs are tried against each folder of `bases` in order, a package URI both as
/// base/pkg/rest and base/rest (the package may be the folder itself).
MeshResolution resolveMeshUri(const std::string& uri,
                              const std::vector<std::filesystem::path>& bases);

}  // namespace refinery
