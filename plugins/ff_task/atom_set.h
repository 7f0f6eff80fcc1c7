#pragma once
/// @file
/// Private to the grounder: the set of reached atoms that relaxed reachability asks about
/// most (a forall over `(obstructs ?x ?g ?o)` asks once per object, pose and binding).
/// Each predicate keeps its atoms as a bit per possible argument list when there are few
/// enough of those (objects^arity up to 2^24 bits, 2 MiB, and 16 MiB for all predicates
/// together, in their order), else as a hash set of the
/// arguments packed into 64 bits, else (many objects, high arity) as a hash set of the
/// argument lists. The first two need no allocation or comparison of lists per query,
/// which took half of a TAMP problem's planning time as an unordered_set of vectors.

#include <cstddef>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "ff_task/lifted_task.h"

namespace refinery::pddl::ff_detail {

class AtomSet {
 public:
  /// `arities[p]`: predicate p's number of arguments; objects are 0 .. num_objects - 1.
  AtomSet(std::size_t num_objects, const std::vector<std::size_t>& arities);

  /// Adds (pred args...); true when it was not there.
  bool insert(int pred, const int* args);
  bool contains(int pred, const int* args) const;

 private:
  enum class Kind { Dense, Packed, Lists };
  struct Table {
    Kind kind = Kind::Dense;
    std::size_t arity = 0;
    std::vector<std::uint64_t> bits;           // Dense
    std::unordered_set<std::uint64_t> packed;  // Packed
    std::unordered_set<Key, KeyHash> lists;    // Lists
  };
  std::uint64_t index(const Table& table, const int* args) const;

  std::uint64_t num_objects_;
  unsigned bits_per_object_;
  std::vector<Table> tables_;
};

}  // namespace refinery::pddl::ff_detail
