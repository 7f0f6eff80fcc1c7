#include "pictures/top_view.h"

#include <algorithm>
#include <cmath>

namespace refinery::app::detail {

namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

Footprint hullOf(const std::vector<Eigen::Vector3d>& points, const Pose& world_T_shape) {
  std::vector<Eigen::Vector2d> xy;
  xy.reserve(points.size());
  for (const auto& p : points) xy.push_back((world_T_shape * p).head<2>());
  Footprint f;
  f.polygon = convexHull(std::move(xy));
  return f;
}

}  // namespace

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper hull
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);  // the last point repeats the first
  return hull;
}

Footprint footprintOf(const Shape& shape, const Pose& world_T_shape) {
  Footprint f;
  switch (shape.type) {
    case Shape::Type::Sphere:
      f.circle = true;
      f.centre = world_T_shape.translation().head<2>();
      f.radius = shape.radius;
      return f;
    case Shape::Type::Cylinder: {
      const Eigen::Vector3d axis = world_T_shape.linear().col(2);
      if (std::abs(axis.z()) > 0.999) {  // upright: a circle
        f.circle = true;
        f.centre = world_T_shape.translation().head<2>();
        f.radius = shape.radius;
        return f;
      }
      std::vector<Eigen::Vector3d> rims;  // lying or tilted: the hull of both rims
      constexpr int kRimPoints = 24;
      for (int i = 0; i < kRimPoints; ++i) {
        const double a = 2.0 * M_PI * i / kRimPoints;
        for (const double z : {-0.5 * shape.length, 0.5 * shape.length})
          rims.emplace_back(shape.radius * std::cos(a), shape.radius * std::sin(a), z);
      }
      return hullOf(rims, world_T_shape);
    }
    case Shape::Type::Box: {
      std::vector<Eigen::Vector3d> corners;
      const Eigen::Vector3d h = 0.5 * shape.box_size;
      for (const double x : {-h.x(), h.x()})
        for (const double y : {-h.y(), h.y()})
          for (const double z : {-h.z(), h.z()}) corners.emplace_back(x, y, z);
      return hullOf(corners, world_T_shape);
    }
    case Shape::Type::Mesh:
      if (shape.mesh == nullptr) return f;
      return hullOf(shape.mesh->vertices, world_T_shape);
  }
  return f;
}

Footprint rectangleFootprint(const Pose& pose, const Eigen::Vector2d& size) {
  std::vector<Eigen::Vector3d> corners;
  for (const double x : {-0.5 * size.x(), 0.5 * size.x()})
    for (const double y : {-0.5 * size.y(), 0.5 * size.y()}) corners.emplace_back(x, y, 0.0);
  return hullOf(corners, pose);
}

}  // namespace refinery::app::detail
