#include "sphere_cover.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "convex_hull_cache.h"

namespace refinery::detail {

namespace {

/// An octree of cells over the box [lo, hi] (in the frame `frame`), each cell standing for
/// the sphere through its corners. A cell whose sphere cannot reach the shape is dropped; one
/// whose sphere lies inside the shape grown by `slack` is kept whole (a large sphere deep
/// inside); any other is split, down to cells whose sphere is no larger than `max_radius`,
/// which are kept when they reach the shape. Every point of the shape lies in a kept cell,
/// so the spheres cover it, and none reaches more than about `slack` beyond it.
template <class Reaches, class Inside>
void coverOctree(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Pose& frame,
                 double max_radius, double padding, Reaches&& reaches, Inside&& inside,
                 std::vector<CoverSphere>& out) {
  const double slack = (1.0 - 1.0 / std::sqrt(3.0)) * max_radius;
  // Start from cells about as large as the box's smallest side.
  const Eigen::Vector3d extent = (hi - lo).cwiseMax(Eigen::Vector3d::Constant(1e-9));
  const double start_edge = std::max(extent.minCoeff(), 2.0 * max_radius / std::sqrt(3.0));
  Eigen::Vector3i n;
  for (int k = 0; k < 3; ++k)
    n[k] = std::max(1, static_cast<int>(std::ceil(extent[k] / start_edge - 1e-9)));
  const Eigen::Vector3d step = extent.cwiseQuotient(n.cast<double>());
  struct Cell {
    Eigen::Vector3d center, half;
  };
  std::vector<Cell> todo;
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k)
        todo.push_back(
            {lo + step.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5)), 0.5 * step});
  while (!todo.empty()) {
    const Cell cell = todo.back();
    todo.pop_back();
    const double radius = cell.half.norm();
    if (!reaches(cell.center, radius)) continue;
    if (radius <= max_radius || inside(cell.center, radius, slack)) {
      out.push_back({frame * cell.center, radius + padding});
      continue;
    }
    const Eigen::Vector3d quarter = 0.5 * cell.half;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d sign((c & 1) ? 1 : -1, (c & 2) ? 1 : -1, (c & 4) ? 1 : -1);
      todo.push_back({cell.center + sign.cwiseProduct(quarter), quarter});
    }
  }
}

void coverBox(const Shape& s, const Pose& frame, double max_radius, double padding,
              std::vector<CoverSphere>& out) {
  const Eigen::Vector3d half = 0.5 * s.box_size;
  coverOctree(
      -half, half, frame, max_radius, padding,
      [&](const Eigen::Vector3d& c, double r) {
        const Eigen::Vector3d q = c.cwiseAbs() - half;
        return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0) <= r;
      },
      [&](const Eigen::Vector3d& c, double r, double slack) {
        return ((c.cwiseAbs().array() + r) <= (half.array() + slack)).all();
      },
      out);
}

void coverCylinder(const Shape& s, const Pose& frame, double max_radius, double padding,
                   std::vector<CoverSphere>& out) {
  const Eigen::Vector3d half(s.radius, s.radius, 0.5 * s.length);
  coverOctree(
      -half, half, frame, max_radius, padding,
      [&](const Eigen::Vector3d& c, double r) {
        const double radial = std::hypot(c.x(), c.y()) - s.radius;
        const double axial = std::abs(c.z()) - half.z();
        return std::min(std::max(radial, axial), 0.0) +
                   std::hypot(std::max(radial, 0.0), std::max(axial, 0.0)) <=
               r;
      },
      [&](const Eigen::Vector3d& c, double r, double slack) {
        return std::hypot(c.x(), c.y()) + r <= s.radius + slack &&
               std::abs(c.z()) + r <= half.z() + slack;
      },
      out);
}

void coverMesh(const Shape& s, const Pose& frame, double max_radius, double padding,
               std::vector<CoverSphere>& out) {
  const auto hull = cachedConvexHull(*s.mesh, 0.0, 0.0, 0);
  const auto [lo, hi] = hullBox(*s.mesh);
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
  // The face planes bound the hull's signed distance from below: a cell reaches the hull
  // unless its sphere lies wholly outside one of them (a superset of the cells that meet
  // it), and a sphere inside every plane moved out by the slack is inside the grown hull.
  auto beyond = [&](const Eigen::Vector3d& c) {
    double most = -std::numeric_limits<double>::infinity();
    for (const auto& [normal, offset] : planes) most = std::max(most, normal.dot(c) - offset);
    return most;
  };
  coverOctree(
      lo, hi, frame, max_radius, padding,
      [&](const Eigen::Vector3d& c, double r) { return beyond(c) <= r; },
      [&](const Eigen::Vector3d& c, double r, double slack) { return beyond(c) + r <= slack; },
      out);
}

}  // namespace

std::pair<Eigen::Vector3d, Eigen::Vector3d> hullBox(const TriangleMesh& mesh) {
  const auto hull = cachedConvexHull(mesh, 0.0, 0.0, 0);
  Eigen::Vector3d lo = hull->vertices.front(), hi = lo;
  for (const auto& v : hull->vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

std::vector<CoverSphere> coverShapes(const std::vector<PlacedShape>& shapes, double max_radius,
                                     double padding) {
  std::vector<CoverSphere> out;
  for (const PlacedShape& placed : shapes) {
    const Shape& s = placed.shape;
    switch (s.type) {
      case Shape::Type::Sphere:
        out.push_back({placed.origin.translation(), s.radius + padding});
        break;
      case Shape::Type::Box: coverBox(s, placed.origin, max_radius, padding, out); break;
      case Shape::Type::Cylinder: coverCylinder(s, placed.origin, max_radius, padding, out); break;
      case Shape::Type::Mesh: coverMesh(s, placed.origin, max_radius, padding, out); break;
    }
  }
  return out;
}

}  // namespace refinery::detail
