#pragma once
/// @file
/// Private to the grounder: phase 1, relaxed reachability. Iterates to a fixpoint over
/// the atoms that are reachable when deletes and negative fluent literals are ignored,
/// enumerating each schema's parameters by joining its top-level positive atoms with the
/// atoms reached so far (so unreachable actions are never built).

#include <cstddef>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "ff_task/atom_set.h"
#include "ff_task/lifted_task.h"

namespace refinery::pddl::ff_detail {

class Reachability {
 public:
  /// Starts from the initial state of `lifted` (which must outlive this).
  explicit Reachability(const LiftedTask& lifted);

  /// Runs to the fixpoint.
  void run();

  /// Whether the atom (pred terms...) under `binding` was reached (for a static
  /// predicate: whether it is true).
  bool isReached(int pred, const std::vector<int>& terms, const std::vector<int>& binding);
  /// How many atoms of `pred` were reached.
  std::size_t tupleCount(int pred) const { return tuple_count_[pred]; }
  /// The reached atoms of `pred`: tupleCount(pred) argument lists of its arity, flat.
  const std::vector<int>& tuples(int pred) const { return tuples_[pred]; }
  /// The reached action bindings (schema id, then its parameters), in the order found.
  const std::vector<Key>& bindings() const { return recorded_; }

 private:
  bool addReached(const Key& key);
  bool relaxedHolds(const CCond& c, std::vector<int>& b, bool positive);
  void relaxedEffects(const CEff& e, std::vector<int>& b);
  void onBinding(std::size_t schema_index, std::vector<int>& b);
  void enumerateFree(std::size_t schema_index, std::vector<int>& b, int p);
  void join(std::size_t schema_index, std::vector<int>& b, std::size_t k);

  const LiftedTask& lifted_;
  AtomSet reached_;
  std::vector<std::vector<int>> tuples_;
  std::vector<std::size_t> tuple_count_;
  /// [predicate][argument position][object]: indices of the reached tuples with that value.
  std::vector<std::vector<std::vector<std::vector<std::uint32_t>>>> by_arg_;
  std::unordered_set<Key, KeyHash> recorded_set_;
  std::vector<Key> recorded_;
  Key scratch_;
  bool changed_ = false;
};

}  // namespace refinery::pddl::ff_detail
