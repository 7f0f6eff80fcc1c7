#pragma once
// The convex hulls of meshes, computed once per process. A run makes a collision world for
// every problem (and the benchmark and training make many problems), each of which needs
// the hulls of all the robot's meshes: the real PR2's 89 links take tens of milliseconds
// of btConvexHullComputer every time. The cache is keyed by the mesh's CONTENT (its
// vertices, compared exactly on a hit, not only hashed) and the hull's parameters, so two
// models that load the same file share it and an edited mesh is never served an old hull.
//
// In memory, not on disk: the hulls of a whole robot cost milliseconds once per process,
// and a disk cache would add invalidation and atomic writes to save that. Thread-safe
// (collision worlds are built from several threads with --jobs).

#include <memory>

#include "convex_hull.h"

namespace refinery::detail {

/// convexHull(mesh, padding, shrink, max_vertices), computed on the first request for this
/// content and these parameters and shared afterwards. Throws as convexHull does.
std::shared_ptr<const ConvexHull> cachedConvexHull(const TriangleMesh& mesh, double padding,
                                                   double shrink, int max_vertices);

}  // namespace refinery::detail
