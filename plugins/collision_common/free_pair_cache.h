#pragma once
// FreePairCache: remembers which pairs were found free, and when, so that a pair neither of
// whose bodies moved since is not tested again. A motion planner for one arm moves a
// handful of links per state; the rest of the robot, the table and the objects on it stay
// put, and their pairs whose boxes overlap (a can resting on the table, neighbouring links
// of the torso) would otherwise run the narrowphase at every check with the same answer.
//
// Only "free" verdicts are kept: a colliding pair is tested again (its contact is wanted
// for a report, and a colliding check ends at once anyway). Entries are indexed by the
// backend's own slots (bodies for Bullet, shape objects for FCL) and are valid for one
// BodyTable::checkedRevision(); the backend clears the cache when it changes (bodies added,
// removed, attached, allowed), which also renumbers the slots.

#include <cstdint>
#include <vector>

namespace refinery::detail {

class FreePairCache {
 public:
  /// Forgets everything; `slots` is the number of slots from now on.
  void reset(std::size_t slots) {
    slots_ = slots;
    tested_at_.assign(slots * slots, 0);
  }
  /// Whether slots i and j were found free at a time t with both changed_at <= t: neither
  /// has moved since. (Clock values start at 1, so an entry never written, 0, is never free.)
  bool knownFree(std::size_t i, std::size_t j, std::uint64_t changed_i,
                 std::uint64_t changed_j) const {
    const std::uint64_t t = tested_at_[index(i, j)];
    return changed_i <= t && changed_j <= t;
  }
  /// Records that slots i and j are free at time `now` (BodyTable::now()).
  void markFree(std::size_t i, std::size_t j, std::uint64_t now) { tested_at_[index(i, j)] = now; }

 private:
  std::size_t index(std::size_t i, std::size_t j) const {
    return i < j ? i * slots_ + j : j * slots_ + i;
  }
  std::size_t slots_ = 0;
  std::vector<std::uint64_t> tested_at_;
};

}  // namespace refinery::detail
