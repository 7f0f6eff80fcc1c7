#pragma once
// Shapes seen from above: the outline a shape casts on the floor plane (world x, y), for
// the run picture.

#include <vector>

#include <Eigen/Core>

#include "refinery/geometry.h"

namespace refinery::app::detail {

/// A circle (upright cylinders, spheres) or a convex polygon (everything else).
struct Footprint {
  bool circle = false;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 0.0;
  std::vector<Eigen::Vector2d> polygon;  ///< counter-clockwise in world x, y
  bool empty() const { return !circle && polygon.empty(); }
};

/// The convex hull of points, counter-clockwise (Andrew's monotone chain).
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

/// The outline of `shape` placed at `world_T_shape`, projected along world z.
Footprint footprintOf(const Shape& shape, const Pose& world_T_shape);

/// A rectangle of extents `size` centred on `pose` (turned by its yaw).
Footprint rectangleFootprint(const Pose& pose, const Eigen::Vector2d& size);

}  // namespace refinery::app::detail
