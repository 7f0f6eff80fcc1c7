#pragma once
// The inner loops of the sphere world: many spheres (structure of arrays, float) against
// one primitive or one sphere, a SIMD batch of spheres at a time (xsimd, Debian's
// libxsimd-dev; the batch is what the compiler's target offers: 4 floats with SSE2). Each
// gives the least signed distance of the spheres to the primitive (surface to surface,
// negative inside), or stops at the first sphere nearer than a threshold.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include <Eigen/Geometry>
#include <xsimd/xsimd.hpp>

namespace refinery::detail {

using FloatBatch = xsimd::batch<float>;
constexpr std::size_t kLanes = FloatBatch::size;

/// Spheres in world coordinates, padded to a whole number of batches with spheres far
/// away (they never come near anything).
struct SphereArrays {
  std::vector<float> x, y, z, r;
  std::size_t count = 0;  ///< real spheres (the rest is padding)
  void resize(std::size_t n) {
    count = n;
    const std::size_t padded = (n + kLanes - 1) / kLanes * kLanes;
    x.assign(padded, 1e18f);
    y.assign(padded, 1e18f);
    z.assign(padded, 1e18f);
    r.assign(padded, 0.0f);
  }
  /// The spheres the loops walk: `count` rounded up to whole batches (the arrays may be
  /// longer, as buffers reused for fewer spheres are).
  std::size_t padded() const { return (count + kLanes - 1) / kLanes * kLanes; }
};

/// The three kinds of exact primitive a sphere meets; a pose as float rows of R^T and t.
struct Primitive {
  enum class Kind { Box, Sphere, Cylinder } kind = Kind::Box;
  float rt[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< world-to-primitive rotation, row major
  float t[3] = {0, 0, 0};                     ///< its centre, world frame
  float half[3] = {
      0, 0, 0};  ///< box: half extents; sphere: radius in [0]; cylinder: radius, -, half length
  void setPose(const Eigen::Isometry3d& pose) {
    const Eigen::Matrix3d r = pose.linear().transpose();
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) rt[3 * i + j] = static_cast<float>(r(i, j));
      t[i] = static_cast<float>(pose.translation()[i]);
    }
  }
};

/// Signed distances of a batch of spheres (centres x, y, z and radii r, world frame) to `p`.
inline FloatBatch signedDistance(const FloatBatch& x, const FloatBatch& y, const FloatBatch& z,
                                 const FloatBatch& r, const Primitive& p) {
  const FloatBatch dx = x - FloatBatch(p.t[0]);
  const FloatBatch dy = y - FloatBatch(p.t[1]);
  const FloatBatch dz = z - FloatBatch(p.t[2]);
  if (p.kind == Primitive::Kind::Sphere)
    return xsimd::sqrt(dx * dx + dy * dy + dz * dz) - r - FloatBatch(p.half[0]);
  // Into the primitive's frame.
  const FloatBatch lx =
      FloatBatch(p.rt[0]) * dx + FloatBatch(p.rt[1]) * dy + FloatBatch(p.rt[2]) * dz;
  const FloatBatch ly =
      FloatBatch(p.rt[3]) * dx + FloatBatch(p.rt[4]) * dy + FloatBatch(p.rt[5]) * dz;
  const FloatBatch lz =
      FloatBatch(p.rt[6]) * dx + FloatBatch(p.rt[7]) * dy + FloatBatch(p.rt[8]) * dz;
  const FloatBatch zero(0.0f);
  if (p.kind == Primitive::Kind::Box) {
    const FloatBatch qx = xsimd::abs(lx) - FloatBatch(p.half[0]);
    const FloatBatch qy = xsimd::abs(ly) - FloatBatch(p.half[1]);
    const FloatBatch qz = xsimd::abs(lz) - FloatBatch(p.half[2]);
    const FloatBatch ox = xsimd::max(qx, zero), oy = xsimd::max(qy, zero),
                     oz = xsimd::max(qz, zero);
    const FloatBatch outside = xsimd::sqrt(ox * ox + oy * oy + oz * oz);
    const FloatBatch inside = xsimd::min(xsimd::max(qx, xsimd::max(qy, qz)), zero);
    return outside + inside - r;
  }
  // A capped cylinder along its z axis.
  const FloatBatch radial = xsimd::sqrt(lx * lx + ly * ly) - FloatBatch(p.half[0]);
  const FloatBatch axial = xsimd::abs(lz) - FloatBatch(p.half[2]);
  const FloatBatch orad = xsimd::max(radial, zero), oax = xsimd::max(axial, zero);
  return xsimd::min(xsimd::max(radial, axial), zero) + xsimd::sqrt(orad * orad + oax * oax) - r;
}

/// Signed distances of one batch of spheres (from index i) to `p`.
inline FloatBatch batchDistance(const SphereArrays& s, std::size_t i, const Primitive& p) {
  return signedDistance(FloatBatch::load_unaligned(&s.x[i]), FloatBatch::load_unaligned(&s.y[i]),
                        FloatBatch::load_unaligned(&s.z[i]), FloatBatch::load_unaligned(&s.r[i]),
                        p);
}

/// A box or sphere primitive broadcast to every lane once, for testing many batches of
/// spheres against it on squared distances, without a square root: a sphere of reach
/// r + limit > 0 is nearer than `limit` to it where its centre lies within r + limit.
struct PrimitiveLanes {
  explicit PrimitiveLanes(const Primitive& p) : box(p.kind == Primitive::Kind::Box) {
    for (int i = 0; i < 9; ++i) rt[i] = FloatBatch(p.rt[i]);
    for (int i = 0; i < 3; ++i) t[i] = FloatBatch(p.t[i]);
    for (int i = 0; i < 3; ++i) half[i] = FloatBatch(p.half[i]);
  }
  /// Centres within `reach_sq` = (r + limit + the sphere primitive's radius)^2 for a
  /// sphere primitive, (r + limit)^2 for a box.
  xsimd::batch_bool<float> within(const FloatBatch& x, const FloatBatch& y, const FloatBatch& z,
                                  const FloatBatch& reach_sq) const {
    const FloatBatch dx = x - t[0], dy = y - t[1], dz = z - t[2];
    if (!box) return dx * dx + dy * dy + dz * dz < reach_sq;
    const FloatBatch zero(0.0f);
    // The centre's distance outside the box along each of its axes (0 inside).
    const FloatBatch ox =
        xsimd::max(xsimd::abs(rt[0] * dx + rt[1] * dy + rt[2] * dz) - half[0], zero);
    const FloatBatch oy =
        xsimd::max(xsimd::abs(rt[3] * dx + rt[4] * dy + rt[5] * dz) - half[1], zero);
    const FloatBatch oz =
        xsimd::max(xsimd::abs(rt[6] * dx + rt[7] * dy + rt[8] * dz) - half[2], zero);
    return ox * ox + oy * oy + oz * oz < reach_sq;
  }
  bool box;
  FloatBatch rt[9], t[3], half[3];
};

/// Whether the centres of a batch of spheres lie nearer than `reach` to the point (px, py,
/// pz); `reach` <= 0: none does.
inline xsimd::batch_bool<float> withinReach(const FloatBatch& x, const FloatBatch& y,
                                            const FloatBatch& z, float px, float py, float pz,
                                            float reach) {
  if (reach <= 0.0f) return xsimd::batch_bool<float>(false);
  const FloatBatch dx = x - FloatBatch(px), dy = y - FloatBatch(py), dz = z - FloatBatch(pz);
  return dx * dx + dy * dy + dz * dz < FloatBatch(reach * reach);
}

/// The same for two batches of centres, lane by lane.
inline xsimd::batch_bool<float> withinReach(const FloatBatch& x, const FloatBatch& y,
                                            const FloatBatch& z, const FloatBatch& px,
                                            const FloatBatch& py, const FloatBatch& pz,
                                            float reach) {
  if (reach <= 0.0f) return xsimd::batch_bool<float>(false);
  const FloatBatch dx = x - px, dy = y - py, dz = z - pz;
  return dx * dx + dy * dy + dz * dz < FloatBatch(reach * reach);
}

/// Signed distances of one batch of spheres of `s` (from i) to sphere k of `o`.
inline FloatBatch batchDistance(const SphereArrays& s, std::size_t i, const SphereArrays& o,
                                std::size_t k) {
  const FloatBatch dx = FloatBatch::load_unaligned(&s.x[i]) - FloatBatch(o.x[k]);
  const FloatBatch dy = FloatBatch::load_unaligned(&s.y[i]) - FloatBatch(o.y[k]);
  const FloatBatch dz = FloatBatch::load_unaligned(&s.z[i]) - FloatBatch(o.z[k]);
  return xsimd::sqrt(dx * dx + dy * dy + dz * dz) - FloatBatch::load_unaligned(&s.r[i]) -
         FloatBatch(o.r[k]);
}

/// The signed distance of every sphere of `s` to `p`, into `out` (room for s.padded()).
inline void distancesTo(const SphereArrays& s, const Primitive& p, float* out) {
  for (std::size_t i = 0; i < s.padded(); i += kLanes)
    batchDistance(s, i, p).store_unaligned(out + i);
}

/// Whether any sphere of `s` is nearer to `p` than `threshold` (signed distance below it).
inline bool anyNearer(const SphereArrays& s, const Primitive& p, float threshold) {
  const FloatBatch limit(threshold);
  for (std::size_t i = 0; i < s.padded(); i += kLanes)
    if (xsimd::any(batchDistance(s, i, p) < limit)) return true;
  return false;
}

/// Whether any sphere of `a` is nearer to any sphere of `b` than `threshold`.
inline bool anyNearer(const SphereArrays& a, const SphereArrays& b, float threshold) {
  const FloatBatch limit(threshold);
  for (std::size_t k = 0; k < b.count; ++k)
    for (std::size_t i = 0; i < a.padded(); i += kLanes)
      if (xsimd::any(batchDistance(a, i, b, k) < limit)) return true;
  return false;
}

/// The least signed distance of the spheres of `s` to `p`, and where (the nearest
/// sphere's index).
inline float leastDistance(const SphereArrays& s, const Primitive& p, std::size_t* nearest) {
  float best = std::numeric_limits<float>::infinity();
  alignas(64) float lanes[kLanes];
  for (std::size_t i = 0; i < s.padded(); i += kLanes) {
    batchDistance(s, i, p).store_unaligned(lanes);
    for (std::size_t l = 0; l < kLanes && i + l < s.count; ++l) {
      if (lanes[l] < best) {
        best = lanes[l];
        if (nearest) *nearest = i + l;
      }
    }
  }
  return best;
}

inline float leastDistance(const SphereArrays& a, const SphereArrays& b, std::size_t* nearest) {
  float best = std::numeric_limits<float>::infinity();
  alignas(64) float lanes[kLanes];
  for (std::size_t k = 0; k < b.count; ++k) {
    for (std::size_t i = 0; i < a.padded(); i += kLanes) {
      batchDistance(a, i, b, k).store_unaligned(lanes);
      for (std::size_t l = 0; l < kLanes && i + l < a.count; ++l) {
        if (lanes[l] < best) {
          best = lanes[l];
          if (nearest) *nearest = i + l;
        }
      }
    }
  }
  return best;
}

}  // namespace refinery::detail
