#pragma once
// Sphere covers: the robot's links (and the objects it holds) as sets of spheres that
// contain their collision geometry, so that a test of the spheres never says "free" where
// the exact geometry collides. Spheres stay spheres; a box, a cylinder or a mesh's convex
// hull is covered by the cells of an octree over its bounding box, each cell by the sphere
// through its corners: large cells deep inside, cells no larger than `max_radius` allows at
// the surface. A spherized URDF (VAMP's, cuRobo's), whose links are spheres already, is
// thus used as it is.

#include <utility>
#include <vector>

#include <Eigen/Core>

#include "refinery/geometry.h"

namespace refinery::detail {

struct CoverSphere {
  Eigen::Vector3d center;  ///< in the body's frame
  double radius = 0.0;
};

/// The spheres covering `shapes` (in their body's frame), every sphere grown by `padding`.
/// `max_radius` bounds the spheres at a shape's surface (a sphere shape keeps its own
/// radius; spheres inside may be larger): the smaller, the tighter the cover and the more
/// spheres. No sphere reaches more than about (1 - 1/sqrt(3)) max_radius beyond the shape.
/// The corners (lowest, highest) of the box around a mesh's convex hull, in its frame.
std::pair<Eigen::Vector3d, Eigen::Vector3d> hullBox(const TriangleMesh& mesh);

std::vector<CoverSphere> coverShapes(const std::vector<PlacedShape>& shapes, double max_radius,
                                     double padding);

}  // namespace refinery::detail
