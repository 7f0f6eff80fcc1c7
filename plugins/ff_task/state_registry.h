#pragma once
/// @file
/// Private to the FF search: the states the searches have met, stored once each, with the
/// parent link (state and operator) that gives a path from the start.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <unordered_set>
#include <utility>
#include <vector>

#include "ff_task/grounding.h"

namespace refinery::pddl::ff_detail {

/// The parent of the start state.
inline constexpr std::uint32_t kNoParent = std::numeric_limits<std::uint32_t>::max();
/// The operator that leads to the start state.
inline constexpr std::size_t kNoOp = std::numeric_limits<std::size_t>::max();

/// Every state seen, stored once; a state's parent link gives a path from the start.
class StateRegistry {
 public:
  explicit StateRegistry(std::size_t words)
      : words_(std::max<std::size_t>(words, 1)), set_(1024, Hash{this}, Equal{this}) {}

  /// The id of `state`, inserting it (with its parent link) when new.
  std::pair<std::uint32_t, bool> insert(const State& state, std::uint32_t parent, std::size_t op) {
    const auto id = static_cast<std::uint32_t>(parents_.size());
    pool_.insert(pool_.end(), state.begin(), state.end());
    if (state.size() < words_) pool_.resize(pool_.size() + words_ - state.size(), 0);
    const auto [it, fresh] = set_.insert(id);
    if (!fresh) {
      pool_.resize(pool_.size() - words_);
      return {*it, false};
    }
    parents_.push_back(parent);
    ops_.push_back(op);
    return {id, true};
  }

  State get(std::uint32_t id) const {
    return State(pool_.begin() + static_cast<std::ptrdiff_t>(id * words_),
                 pool_.begin() + static_cast<std::ptrdiff_t>((id + 1) * words_));
  }
  std::uint32_t parent(std::uint32_t id) const { return parents_[id]; }
  std::size_t op(std::uint32_t id) const { return ops_[id]; }
  std::size_t size() const { return parents_.size(); }

 private:
  struct Hash {
    const StateRegistry* r;
    std::size_t operator()(std::uint32_t id) const {
      std::uint64_t h = 0x9e3779b97f4a7c15ull;
      const std::uint64_t* w = r->pool_.data() + id * r->words_;
      for (std::size_t i = 0; i < r->words_; ++i) {
        h ^= w[i] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
      }
      return static_cast<std::size_t>(h);
    }
  };
  struct Equal {
    const StateRegistry* r;
    bool operator()(std::uint32_t a, std::uint32_t b) const {
      return std::equal(r->pool_.begin() + static_cast<std::ptrdiff_t>(a * r->words_),
                        r->pool_.begin() + static_cast<std::ptrdiff_t>((a + 1) * r->words_),
                        r->pool_.begin() + static_cast<std::ptrdiff_t>(b * r->words_));
    }
  };
  std::size_t words_;
  std::vector<std::uint64_t> pool_;
  std::vector<std::uint32_t> parents_;
  std::vector<std::size_t> ops_;
  std::unordered_set<std::uint32_t, Hash, Equal> set_;
};

}  // namespace refinery::pddl::ff_detail
