#pragma once
// Convex hulls of meshes (Bullet's btConvexHullComputer) and padding of shapes. Both
// collision plugins collide a mesh as the SAME hull computed here, so their verdicts agree.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "refinery/geometry.h"

namespace refinery::detail {

struct ConvexHull {
  std::vector<Eigen::Vector3d> vertices;
  /// Vertex indices of each face, counter-clockwise seen from outside.
  std::vector<std::vector<int>> faces;
  /// How much the hull was actually shrunk (the request is clamped for thin meshes).
  double shrink = 0.0;
};

/// The hull of the mesh's vertices grown by `padding` (approximately: the vertices are
/// offset along 26 directions) and then shrunk by `shrink` (every face moved inwards, as
/// Bullet wants for a hull it rounds by a margin of that size). With `max_vertices` > 0 a
/// hull with more vertices is simplified to the hull of its extreme vertices in
/// `max_vertices` directions spread over the sphere (it lies inside the exact hull and
/// touches it in those directions). Throws Error when the mesh is degenerate (fewer than
/// 4 non-coplanar vertices).
ConvexHull convexHull(const TriangleMesh& mesh, double padding = 0.0, double shrink = 0.0,
                      int max_vertices = 0);

/// A box, sphere or cylinder grown by `padding` on every side (meshes are returned as they
/// are; pad them through convexHull).
Shape paddedPrimitive(const Shape& shape, double padding);

}  // namespace refinery::detail
