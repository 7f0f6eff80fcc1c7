#pragma once
// MovedBodyBroadphase: which checked pairs of bodies have overlapping boxes, kept up to date
// by re-testing only the bodies whose box changed since the last query.
//
// Why not Bullet's btDbvtBroadphase: a motion planner's query teleports a handful of links
// (one arm) and leaves the rest of the robot and the scene where they were. The Dbvt
// re-inserts every moved leaf and collides its trees again each query to find the moved
// proxies' pairs, and its hashed pair cache then adds and removes pairs one by one; that
// was the largest single cost of a pr2_lite arm check. Here each body keeps a row of bits,
// one per other body, "boxes overlap and the pair is checked"; a query re-tests the moved
// bodies' boxes against every box (a few hundred comparisons for one arm) and rewrites
// their bits, and the pairs are then read off the rows. Bodies are few (tens, up to about a
// hundred for the real PR2), so a flat scan beats a tree.
//
// Boxes are tested with Bullet's TestAabbAgainstAabb2 rule (touching counts as
// overlapping), on the tight boxes the plugin gives it, so the pairs are exactly those
// whose tight boxes overlap: the pairs the Dbvt found and the plugin's filter let through.

#include <algorithm>
#include <cstdint>
#include <vector>

#include <LinearMath/btVector3.h>

namespace refinery::detail {

class BodyTable;

class MovedBodyBroadphase {
 public:
  /// Forgets every box and pair; `table` says which pairs are checked from now on (until the
  /// next reset) and how many bodies there are. Every body starts without a box.
  void reset(const BodyTable& table);
  /// Gives body `id` its box (a body never given one overlaps nothing); its pairs are
  /// re-tested by the next update().
  void setBox(std::size_t id, const btVector3& lo, const btVector3& hi);
  /// Re-tests the pairs of the bodies given a box since the last update, and calls
  /// separated(a, b), a < b, for every pair whose boxes overlapped and do no longer.
  template <class Separated>
  void update(Separated&& separated) {
    for (const std::size_t id : dirty_) {
      retest(id);
      is_dirty_[id] = 0;
      for (const std::size_t other : separated_)
        separated(std::min(id, other), std::max(id, other));
    }
    dirty_.clear();
  }

  /// Calls visit(a, b) with a < b for every checked pair whose boxes overlap, in order of a
  /// then b, until visit returns false. Returns false when it was stopped.
  template <class Visit>
  bool forEachPair(Visit&& visit) const {
    for (std::size_t a = 0; a < size_; ++a) {
      const std::uint64_t* row = &rows_[a * words_];
      // Only b > a: the bits of the words before a's own word are pairs already visited.
      for (std::size_t w = a / 64; w < words_; ++w) {
        std::uint64_t bits = row[w];
        if (w == a / 64) bits &= ~std::uint64_t{0} << (a % 64) << 1;
        while (bits != 0) {
          const std::size_t b = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
          bits &= bits - 1;
          if (!visit(a, b)) return false;
        }
      }
    }
    return true;
  }

 private:
  /// Rewrites body id's bits (and its column in the other rows); the bodies whose pair
  /// with it stopped overlapping go to separated_.
  void retest(std::size_t id);
  /// Bit k: body id's box overlaps body first + k's, for k < count <= 64.
  std::uint64_t overlapBits(std::size_t id, std::size_t first, std::size_t count) const;

  std::size_t size_ = 0;
  std::size_t words_ = 0;               // 64-bit words per row
  std::vector<std::uint64_t> rows_;     // size_ rows of words_: overlapping checked pairs
  std::vector<std::uint64_t> checked_;  // like rows_: the pairs the table checks
  // The boxes, one array per bound so that the scan of one body against all reads them in
  // order.
  std::vector<double> lo_x_, lo_y_, lo_z_, hi_x_, hi_y_, hi_z_;
  std::vector<std::size_t> dirty_;      // bodies given a box since the last update
  std::vector<std::uint8_t> is_dirty_;  // parallel to the bodies
  std::vector<std::size_t> separated_;  // retest's output, kept to avoid allocations
};

}  // namespace refinery::detail
