#include "moved_body_broadphase.h"

#include <algorithm>
#include <limits>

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

void MovedBodyBroadphase::retest(std::size_t id) {
  std::uint64_t* row = &rows_[id * words_];
  const std::uint64_t* checked = &checked_[id * words_];
  const std::uint64_t own_bit = std::uint64_t{1} << (id % 64);
  separated_.clear();
  for (std::size_t w = 0; w < words_; ++w) {
    const std::size_t first = w * 64;
    const std::size_t count = std::min<std::size_t>(64, size_ - first);
    std::uint64_t bits = 0;
    for (std::size_t k = 0; k < count; ++k)
      bits |= static_cast<std::uint64_t>(overlap(id, first + k)) << k;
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
