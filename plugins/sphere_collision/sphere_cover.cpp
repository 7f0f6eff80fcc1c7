#include "sphere_cover.h"

#include <algorithm>
#include <cmath>

#include "convex_hull_cache.h"

namespace refinery::detail {

namespace {

/// Cells of a grid over the box [lo, hi] (its frame: `frame`) no larger than a cube of
/// edge 2 max_radius / sqrt(3); each cell whose circumsphere `reaches` the shape gives a
/// sphere.
template <class Reaches>
void coverGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Pose& frame,
               double max_radius, double padding, Reaches&& reaches,
               std::vector<CoverSphere>& out) {
  const double edge = 2.0 * max_radius / std::sqrt(3.0);
  Eigen::Vector3i n;
  Eigen::Vector3d step;
  for (int k = 0; k < 3; ++k) {
    const double extent = std::max(hi[k] - lo[k], 1e-9);
    n[k] = std::max(1, static_cast<int>(std::ceil(extent / edge - 1e-9)));
    step[k] = extent / n[k];
  }
  const double radius = 0.5 * step.norm();
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k) {
        const Eigen::Vector3d c =
            lo + step.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
        if (!reaches(c, radius)) continue;
        out.push_back({frame * c, radius + padding});
      }
}

}  // namespace

std::vector<CoverSphere> coverShapes(const std::vector<PlacedShape>& shapes, double max_radius,
                                     double padding) {
  std::vector<CoverSphere> out;
  for (const PlacedShape& placed : shapes) {
    const Shape& s = placed.shape;
    const Pose& frame = placed.origin;
    switch (s.type) {
      case Shape::Type::Sphere: out.push_back({frame.translation(), s.radius + padding}); break;
      case Shape::Type::Box: {
        const Eigen::Vector3d half = 0.5 * s.box_size;
        coverGrid(
            -half, half, frame, max_radius, padding,
            [](const Eigen::Vector3d&, double) { return true; }, out);
        break;
      }
      case Shape::Type::Cylinder: {
        const Eigen::Vector3d half(s.radius, s.radius, 0.5 * s.length);
        // A cell reaches the cylinder when its circumsphere reaches the disk's radius.
        coverGrid(
            -half, half, frame, max_radius, padding,
            [&](const Eigen::Vector3d& c, double r) {
              return std::hypot(c.x(), c.y()) - r <= s.radius;
            },
            out);
        break;
      }
      case Shape::Type::Mesh: {
        const auto hull = cachedConvexHull(*s.mesh, 0.0, 0.0, 0);
        Eigen::Vector3d lo = hull->vertices.front(), hi = lo;
        for (const auto& v : hull->vertices) {
          lo = lo.cwiseMin(v);
          hi = hi.cwiseMax(v);
        }
        // The hull's face planes: a cell reaches the hull unless its circumsphere lies
        // wholly outside one of them (a superset of the cells that meet it).
        std::vector<std::pair<Eigen::Vector3d, double>> planes;
        for (const auto& face : hull->faces) {
          if (face.size() < 3) continue;
          const Eigen::Vector3d& a = hull->vertices[static_cast<std::size_t>(face[0])];
          const Eigen::Vector3d& b = hull->vertices[static_cast<std::size_t>(face[1])];
          const Eigen::Vector3d& c = hull->vertices[static_cast<std::size_t>(face[2])];
          Eigen::Vector3d normal = (b - a).cross(c - a);
          if (normal.norm() < 1e-12) continue;
          normal.normalize();
          planes.emplace_back(normal, normal.dot(a));
        }
        coverGrid(
            lo, hi, frame, max_radius, padding,
            [&](const Eigen::Vector3d& c, double r) {
              for (const auto& [normal, offset] : planes)
                if (normal.dot(c) - offset > r) return false;
              return true;
            },
            out);
        break;
      }
    }
  }
  return out;
}

}  // namespace refinery::detail
