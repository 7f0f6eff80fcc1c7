#pragma once
// Sphere covers: the robot's links (and the objects it holds) as sets of spheres that
// contain their collision geometry, so that a test of the spheres never says "free" where
// the exact geometry collides. Spheres stay spheres; a box is covered by a grid of cells
// no larger than the cover's `max_radius` allows, each cell by the sphere through its
// corners; a cylinder likewise (only the cells that reach into it); a mesh as the cells of
// a grid over its convex hull's box that reach into the hull. A spherized URDF (VAMP's,
// cuRobo's), whose links are spheres already, is thus used as it is.

#include <vector>

#include <Eigen/Core>

#include "refinery/geometry.h"

namespace refinery::detail {

struct CoverSphere {
  Eigen::Vector3d center;  ///< in the body's frame
  double radius = 0.0;
};

/// The spheres covering `shapes` (in their body's frame), every sphere grown by `padding`.
/// `max_radius` bounds the spheres of a grid (a sphere shape keeps its own radius): the
/// smaller, the tighter the cover and the more spheres (a cell's sphere reaches at most
/// (1 - 1/sqrt(3)) max_radius beyond a box face).
std::vector<CoverSphere> coverShapes(const std::vector<PlacedShape>& shapes, double max_radius,
                                     double padding);

}  // namespace refinery::detail
