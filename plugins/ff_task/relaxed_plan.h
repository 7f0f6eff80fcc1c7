#pragma once
/// @file
/// Private to the FF search: h_FF, the length of a relaxed plan, and the helpful actions
/// it suggests. Two ways to find the relaxed plan: FF's layered relaxed planning graph
/// (Hoffmann & Nebel 2001) or h_add best supporters (as Fast Downward's FF heuristic).

#include <cstddef>
#include <limits>
#include <vector>

#include "ff_task/grounding.h"

namespace refinery::pddl::ff_detail {

/// The heuristic value of a state from which the relaxed goal is unreachable.
inline constexpr int kInfinity = std::numeric_limits<int>::max();

/// The delete relaxation: one relaxed action per operator (its unconditional adds) and
/// one per conditional effect (precondition plus effect condition).
///
/// Negative literals: with `negated_atoms`, each atom a condition or the goal tests
/// negatively gets a complement atom "not a", true where a is false and added by every
/// effect that deletes a (as Fast Downward's translator does). Without it they are
/// dropped. Both keep it a relaxation; the complements let h_FF see what a negative
/// precondition costs: in pick_place, `(forall (?x) (not (obstructs ?x ?g ?o)))` costs
/// nothing without them, so the heuristic is blind to every obstruction a failure added,
/// and the search wanders 100 000 states where it should follow the moves that clear them.
class RelaxedPlanGraph {
 public:
  /// `task` must outlive this.
  RelaxedPlanGraph(const GroundTask& task, bool negated_atoms);

  /// h_FF with h_add best supporters (as in Fast Downward's FF heuristic): the relaxed
  /// plan is the union of best supporters back from the goals; helpful actions are its
  /// actions that are applicable in `state`.
  int evaluateAdd(const State& state, std::vector<std::size_t>* helpful);

  /// h_FF of `state` (kInfinity when the goal is relaxed-unreachable). Fills `helpful`
  /// with the operators applicable in `state` that achieve a layer-1 subgoal.
  int evaluate(const State& state, std::vector<std::size_t>* helpful);

 private:
  struct RelaxedAction {
    std::size_t op;
    std::vector<AtomId> pre;
    std::vector<AtomId> add;
  };

  void addAction(std::size_t op, std::vector<AtomId> pre, std::vector<AtomId> add);
  bool isGoal(AtomId a) const { return is_goal_[a] != 0; }
  /// FF's relaxed plan extraction from the graph evaluate() built; returns its length.
  int extract(std::vector<std::size_t>* helpful);
  /// The helpful actions of extract(): layer-0 actions that add a layer-1 subgoal.
  void collectHelpful(std::vector<std::size_t>& helpful);

  static constexpr AtomId kNoComplement = std::numeric_limits<AtomId>::max();

  const GroundTask& task_;
  std::vector<AtomId> complement_;  ///< per task atom: its complement's id, or kNoComplement
  std::vector<AtomId> negated_;     ///< the task atoms that have a complement, in id order
  std::vector<AtomId> goal_;        ///< the relaxed goal: positive atoms and complements
  std::vector<RelaxedAction> actions_;
  std::vector<std::vector<std::size_t>> pre_of_;
  std::vector<std::vector<std::size_t>> achievers_;
  std::vector<std::size_t> no_pre_;
  std::vector<int> level_;
  std::vector<int> counter_;
  std::vector<int> pre_count_;
  std::vector<std::size_t> layer0_;  ///< relaxed actions applicable in the evaluated state
  std::vector<int> action_level_;
  std::vector<unsigned> marked_;
  std::vector<long> cost_;
  std::vector<std::size_t> supporter_;
  std::vector<char> is_goal_;
  std::vector<long> pre_sum_;
  std::vector<AtomId> stack_;
  std::vector<unsigned> true_stamp_;
  std::vector<int> true_layer_;
  std::vector<unsigned> op_used_;
  unsigned stamp_ = 0;
  std::vector<AtomId> frontier_;
  std::vector<AtomId> next_;
  std::vector<std::vector<AtomId>> layers_;
  std::vector<std::size_t> used_ops_;
};

}  // namespace refinery::pddl::ff_detail
