#include "convex_hull_cache.h"

#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <string_view>
#include <tuple>
#include <vector>

namespace refinery::detail {

namespace {

struct Entry {
  std::vector<Eigen::Vector3d> vertices;  // the mesh's, to tell hash collisions apart
  std::shared_ptr<const ConvexHull> hull;
};

using Key = std::tuple<std::size_t, double, double, int>;  // content hash, parameters

std::size_t contentHash(const std::vector<Eigen::Vector3d>& vertices) {
  const std::string_view bytes(reinterpret_cast<const char*>(vertices.data()),
                               vertices.size() * sizeof(Eigen::Vector3d));
  return std::hash<std::string_view>()(bytes);
}

bool sameVertices(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(Eigen::Vector3d)) == 0;
}

}  // namespace

std::shared_ptr<const ConvexHull> cachedConvexHull(const TriangleMesh& mesh, double padding,
                                                   double shrink, int max_vertices) {
  static std::mutex mutex;
  static std::multimap<Key, Entry> cache;
  const Key key(contentHash(mesh.vertices), padding, shrink, max_vertices);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto [first, last] = cache.equal_range(key);
    for (auto it = first; it != last; ++it)
      if (sameVertices(it->second.vertices, mesh.vertices)) return it->second.hull;
  }
  // Computed outside the lock: another thread may compute the same hull meanwhile, which
  // costs time once but gives the identical result.
  auto hull = std::make_shared<const ConvexHull>(convexHull(mesh, padding, shrink, max_vertices));
  const std::lock_guard<std::mutex> lock(mutex);
  const auto [first, last] = cache.equal_range(key);
  for (auto it = first; it != last; ++it)
    if (sameVertices(it->second.vertices, mesh.vertices)) return it->second.hull;
  cache.emplace(key, Entry{mesh.vertices, hull});
  return hull;
}

}  // namespace refinery::detail
