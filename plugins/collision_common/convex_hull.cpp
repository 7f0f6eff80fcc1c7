#include "convex_hull.h"

#include <algorithm>
#include <cmath>

#include <LinearMath/btConvexHullComputer.h>

#include "refinery/error.h"

namespace refinery::detail {

namespace {

/// Extreme points of the hull in `count` directions of a Fibonacci sphere, as x y z
/// triples taken from the input `coords` (the computer's own vertices are rounded).
std::vector<double> extremePoints(const btConvexHullComputer& hull,
                                  const std::vector<double>& coords, int count) {
  std::vector<int> chosen;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < count; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / count;
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    const btVector3 d(r * std::cos(golden * k), r * std::sin(golden * k), z);
    int best = 0;
    for (int i = 1; i < hull.vertices.size(); ++i)
      if (hull.vertices[i].dot(d) > hull.vertices[best].dot(d)) best = i;
    chosen.push_back(hull.original_vertex_index[best]);
  }
  std::sort(chosen.begin(), chosen.end());
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  std::vector<double> out;
  for (int i : chosen) out.insert(out.end(), coords.begin() + 3 * i, coords.begin() + 3 * i + 3);
  return out;
}

}  // namespace

ConvexHull convexHull(const TriangleMesh& mesh, double padding, double shrink, int max_vertices) {
  std::vector<double> coords;
  if (padding > 0.0) {
    std::vector<Eigen::Vector3d> directions;
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z)
          if (x != 0 || y != 0 || z != 0)
            directions.push_back(Eigen::Vector3d(x, y, z).normalized());
    coords.reserve(mesh.vertices.size() * directions.size() * 3);
    for (const auto& v : mesh.vertices)
      for (const auto& d : directions) {
        const Eigen::Vector3d p = v + padding * d;
        coords.insert(coords.end(), {p.x(), p.y(), p.z()});
      }
  } else {
    coords.reserve(mesh.vertices.size() * 3);
    for (const auto& v : mesh.vertices) coords.insert(coords.end(), {v.x(), v.y(), v.z()});
  }
  btConvexHullComputer computer;
  const int stride = 3 * static_cast<int>(sizeof(double));
  if (max_vertices > 0) {
    computer.compute(coords.data(), stride, static_cast<int>(coords.size() / 3), 0.0, 0.0);
    if (computer.vertices.size() > max_vertices)
      coords = extremePoints(computer, coords, max_vertices);
  }
  const double applied = computer.compute(
      coords.data(), stride, static_cast<int>(coords.size() / 3), shrink, shrink > 0.0 ? 0.5 : 0.0);
  const std::string source = mesh.source.empty() ? std::string("a mesh") : "mesh " + mesh.source;
  if (computer.vertices.size() < 4 || computer.faces.size() < 4)
    throw Error("convex hull of " + source + " is degenerate (flat or fewer than 4 vertices)");

  ConvexHull hull;
  hull.shrink = applied > 0.0 ? applied : 0.0;
  hull.vertices.reserve(static_cast<std::size_t>(computer.vertices.size()));
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int i = 0; i < computer.vertices.size(); ++i) {
    // The computer rounds its vertices to a grid; without shrinking they are input points,
    // which are taken as they were given.
    const int original = computer.original_vertex_index.size() == computer.vertices.size()
                             ? computer.original_vertex_index[i]
                             : -1;
    if (applied <= 0.0 && original >= 0) {
      const auto k = static_cast<std::size_t>(3 * original);
      hull.vertices.emplace_back(coords[k], coords[k + 1], coords[k + 2]);
    } else {
      const btVector3& v = computer.vertices[i];
      hull.vertices.emplace_back(v.x(), v.y(), v.z());
    }
    centre += hull.vertices.back();
  }
  centre /= static_cast<double>(hull.vertices.size());
  for (int f = 0; f < computer.faces.size(); ++f) {
    std::vector<int> face;
    const btConvexHullComputer::Edge* first = &computer.edges[computer.faces[f]];
    const btConvexHullComputer::Edge* edge = first;
    do {
      face.push_back(edge->getSourceVertex());
      edge = edge->getNextEdgeOfFace();
    } while (edge != first);
    if (face.size() < 3) continue;
    // Orient outwards: the face normal must point away from the hull's centre.
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    const Eigen::Vector3d& p0 = hull.vertices[static_cast<std::size_t>(face[0])];
    for (std::size_t k = 1; k + 1 < face.size(); ++k)
      normal += (hull.vertices[static_cast<std::size_t>(face[k])] - p0)
                    .cross(hull.vertices[static_cast<std::size_t>(face[k + 1])] - p0);
    if (normal.dot(p0 - centre) < 0.0) std::reverse(face.begin(), face.end());
    hull.faces.push_back(std::move(face));
  }
  return hull;
}

Shape paddedPrimitive(const Shape& shape, double padding) {
  if (padding <= 0.0) return shape;
  Shape s = shape;
  switch (shape.type) {
    case Shape::Type::Box: s.box_size += Eigen::Vector3d::Constant(2.0 * padding); break;
    case Shape::Type::Sphere: s.radius += padding; break;
    case Shape::Type::Cylinder:
      s.radius += padding;
      s.length += 2.0 * padding;
      break;
    case Shape::Type::Mesh: break;
  }
  return s;
}

}  // namespace refinery::detail
