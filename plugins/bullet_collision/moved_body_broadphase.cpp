#include "moved_body_broadphase.h"

#include <algorithm>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "body_table.h"

namespace refinery::detail {

void MovedBodyBroadphase::reset(const BodyTable& table) {
  size_ = table.size();
  words_ = (size_ + 63) / 64;
  rows_.assign(size_ * words_, 0);
  checked_.assign(size_ * words_, 0);
  for (std::size_t a = 0; a < size_; ++a)
    for (std::size_t b = 0; b < size_; ++b)
      if (a != b && table.checked(a, b))
        checked_[a * words_ + b / 64] |= std::uint64_t{1} << (b % 64);
  // No box: lo > hi on every axis, so no overlap test passes, not even against itself.
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (auto* v : {&lo_x_, &lo_y_, &lo_z_}) v->assign(size_, inf);
  for (auto* v : {&hi_x_, &hi_y_, &hi_z_}) v->assign(size_, -inf);
  dirty_.clear();
  is_dirty_.assign(size_, 0);
}

void MovedBodyBroadphase::setBox(std::size_t id, const btVector3& lo, const btVector3& hi) {
  lo_x_[id] = lo.x();
  lo_y_[id] = lo.y();
  lo_z_[id] = lo.z();
  hi_x_[id] = hi.x();
  hi_y_[id] = hi.y();
  hi_z_[id] = hi.z();
  if (!is_dirty_[id]) {
    is_dirty_[id] = 1;
    dirty_.push_back(id);
  }
}

std::uint64_t MovedBodyBroadphase::overlapBits(std::size_t id, std::size_t first,
                                               std::size_t count) const {
  // Bullet's TestAabbAgainstAabb2 (touching boxes overlap) of body id against bodies
  // first .. first + count - 1, one bit each. This scan is the inner loop of a query: the
  // bounds are read through plain pointers and compared without branches, two boxes at a
  // time where SSE2 is there (every x86-64).
  const double *olx = lo_x_.data(), *oly = lo_y_.data(), *olz = lo_z_.data();
  const double *ohx = hi_x_.data(), *ohy = hi_y_.data(), *ohz = hi_z_.data();
  std::uint64_t bits = 0;
  std::size_t k = 0;
#if defined(__SSE2__)
  const __m128d lx = _mm_set1_pd(olx[id]), ly = _mm_set1_pd(oly[id]), lz = _mm_set1_pd(olz[id]);
  const __m128d hx = _mm_set1_pd(ohx[id]), hy = _mm_set1_pd(ohy[id]), hz = _mm_set1_pd(ohz[id]);
  for (; k + 2 <= count; k += 2) {
    const std::size_t j = first + k;
    __m128d m = _mm_and_pd(_mm_cmple_pd(lx, _mm_loadu_pd(ohx + j)),
                           _mm_cmpge_pd(hx, _mm_loadu_pd(olx + j)));
    m = _mm_and_pd(m, _mm_cmple_pd(ly, _mm_loadu_pd(ohy + j)));
    m = _mm_and_pd(m, _mm_cmpge_pd(hy, _mm_loadu_pd(oly + j)));
    m = _mm_and_pd(m, _mm_cmple_pd(lz, _mm_loadu_pd(ohz + j)));
    m = _mm_and_pd(m, _mm_cmpge_pd(hz, _mm_loadu_pd(olz + j)));
    bits |= static_cast<std::uint64_t>(_mm_movemask_pd(m)) << k;
  }
#endif
  const double lx1 = olx[id], ly1 = oly[id], lz1 = olz[id];
  const double hx1 = ohx[id], hy1 = ohy[id], hz1 = ohz[id];
  for (; k < count; ++k) {
    const std::size_t j = first + k;
    const bool overlap = (lx1 <= ohx[j]) & (hx1 >= olx[j]) & (ly1 <= ohy[j]) & (hy1 >= oly[j]) &
                         (lz1 <= ohz[j]) & (hz1 >= olz[j]);
    bits |= static_cast<std::uint64_t>(overlap) << k;
  }
  return bits;
}

void MovedBodyBroadphase::retest(std::size_t id) {
  std::uint64_t* row = &rows_[id * words_];
  const std::uint64_t* checked = &checked_[id * words_];
  const std::uint64_t own_bit = std::uint64_t{1} << (id % 64);
  separated_.clear();
  for (std::size_t w = 0; w < words_; ++w) {
    const std::size_t first = w * 64;
    std::uint64_t bits = overlapBits(id, first, std::min<std::size_t>(64, size_ - first));
    bits &= checked[w];
    // The pairs whose bit flipped: the other body's row gets the same answer (a pair of two
    // moved bodies is re-tested from both sides and agrees).
    std::uint64_t flipped = bits ^ row[w];
    row[w] = bits;
    while (flipped != 0) {
      const int k = __builtin_ctzll(flipped);
      flipped &= flipped - 1;
      const std::size_t other = first + static_cast<std::size_t>(k);
      rows_[other * words_ + id / 64] ^= own_bit;
      if ((bits >> k & 1) == 0) separated_.push_back(other);
    }
  }
}

}  // namespace refinery::detail
