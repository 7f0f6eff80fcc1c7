// The convex hulls both collision plugins collide meshes as: exact, padded, simplified.
#include <gtest/gtest.h>

#include <cmath>

#include "convex_hull.h"
#include "convex_hull_cache.h"
#include "refinery/error.h"

namespace refinery::detail {
namespace {

/// A UV sphere of radius r with `n` rings and `n` segments (many vertices on its hull).
TriangleMesh uvSphere(double r, int n) {
  TriangleMesh m;
  m.vertices.emplace_back(0, 0, r);
  for (int i = 1; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double theta = M_PI * i / n;
      const double phi = 2 * M_PI * j / n;
      m.vertices.emplace_back(r * std::sin(theta) * std::cos(phi),
                              r * std::sin(theta) * std::sin(phi), r * std::cos(theta));
    }
  m.vertices.emplace_back(0, 0, -r);
  m.triangles.emplace_back(0, 1, 2);  // only vertices matter for a hull
  return m;
}

double maxX(const ConvexHull& h) {
  double x = -1e9;
  for (const auto& v : h.vertices) x = std::max(x, v.x());
  return x;
}

TEST(ConvexHull, ExactHullKeepsTheExtremeVerticesWithOutwardFaces) {
  const TriangleMesh sphere = uvSphere(0.1, 16);
  const ConvexHull hull = convexHull(sphere);
  EXPECT_EQ(hull.vertices.size(), sphere.vertices.size());  // every vertex is extreme
  EXPECT_NEAR(maxX(hull), 0.1, 1e-12);
  for (const auto& face : hull.faces) {
    ASSERT_GE(face.size(), 3u);
    const Eigen::Vector3d& p0 = hull.vertices[static_cast<std::size_t>(face[0])];
    const Eigen::Vector3d n = (hull.vertices[static_cast<std::size_t>(face[1])] - p0)
                                  .cross(hull.vertices[static_cast<std::size_t>(face[2])] - p0);
    EXPECT_GT(n.dot(p0), 0.0) << "face normals point away from the centre";
  }
}

TEST(ConvexHull, SimplifiedHullHasAtMostTheRequestedVerticesAllFromTheMesh) {
  const TriangleMesh sphere = uvSphere(0.1, 16);
  const ConvexHull hull = convexHull(sphere, 0.0, 0.0, 24);
  EXPECT_LE(hull.vertices.size(), 24u);
  EXPECT_GE(hull.vertices.size(), 8u);
  for (const auto& v : hull.vertices) EXPECT_NEAR(v.norm(), 0.1, 1e-9);  // original vertices
  // A hull smaller than the limit is left alone.
  EXPECT_EQ(convexHull(sphere, 0.0, 0.0, 1000).vertices.size(), sphere.vertices.size());
}

TEST(ConvexHull, PaddingGrowsAndShrinkingShrinks) {
  const TriangleMesh sphere = uvSphere(0.1, 16);
  EXPECT_NEAR(maxX(convexHull(sphere, 0.01)), 0.11, 1e-9);
  const ConvexHull shrunk = convexHull(sphere, 0.0, 0.002);
  EXPECT_NEAR(shrunk.shrink, 0.002, 1e-12);
  EXPECT_LT(maxX(shrunk), 0.1 - 0.0015);
}

TEST(ConvexHullCache, SameContentSharesOneHullAndAnyChangeGetsItsOwn) {
  const TriangleMesh a = uvSphere(0.1, 8);
  TriangleMesh copy = a;  // another object with the same vertices (a second model load)
  copy.source = "elsewhere.stl";
  const auto first = cachedConvexHull(a, 0.0, 0.0, 0);
  EXPECT_EQ(cachedConvexHull(copy, 0.0, 0.0, 0), first);
  EXPECT_EQ(first->vertices.size(), convexHull(a).vertices.size());
  // Other parameters, or one vertex moved: another hull, computed for that input.
  EXPECT_NE(cachedConvexHull(a, 0.01, 0.0, 0), first);
  EXPECT_NE(cachedConvexHull(a, 0.0, 0.0, 12), first);
  copy.vertices[1].x() += 0.2;  // now the farthest in x
  const auto moved = cachedConvexHull(copy, 0.0, 0.0, 0);
  EXPECT_NE(moved, first);
  EXPECT_GT(maxX(*moved), maxX(*first));
}

TEST(ConvexHull, FlatMeshesAreRefused) {
  TriangleMesh flat;
  flat.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  flat.source = "flat.stl";
  try {
    convexHull(flat);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("flat.stl"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace refinery::detail
