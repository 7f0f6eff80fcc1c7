#pragma once
/// @file
/// Grounding: a Task's actions instantiated over its objects, keeping only what relaxed
/// reachability from the initial state allows. Static predicates, equality and
/// quantifiers are compiled away; disjunctions become several operators (DNF) with the
/// same name and arguments; negative literals stay as such (the search tests them;
/// h_FF sees them through complement atoms, relaxed_plan.h); conditional effects stay
/// conditional.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace refinery::pddl {

class Task;

using AtomId = std::uint32_t;

/// A conjunction of literals over ground atoms.
struct GroundCondition {
  std::vector<AtomId> positive;
  std::vector<AtomId> negative;
  bool empty() const { return positive.empty() && negative.empty(); }
};

/// Adds and deletes that happen when `condition` holds in the state the action is applied
/// in (an empty condition: always).
struct GroundEffect {
  GroundCondition condition;
  std::vector<AtomId> add;
  std::vector<AtomId> del;
};

struct GroundOperator {
  std::string name;               ///< the action schema
  std::vector<std::string> args;  ///< the objects bound to its parameters
  GroundCondition precondition;
  std::vector<GroundEffect> effects;
  double cost = 1.0;  ///< action cost (1 without :action-costs)
  /// Compiles a disjunctive goal: reaching it adds the goal atom; not part of the plan.
  bool goal_operator = false;
};

/// A grounded task. States are bitsets over `atoms` (see State).
struct GroundTask {
  std::vector<std::string> atoms;  ///< "(pred a b)", index = AtomId
  std::vector<GroundOperator> operators;
  std::vector<AtomId> init;  ///< the atoms true initially
  GroundCondition goal;
  /// The goal simplified to false (e.g. it needs an unreachable atom).
  bool goal_impossible = false;
  /// Then: the goal's atoms that are never reached (of a conjunctive goal), "(pred a b)".
  std::vector<std::string> unreachable_goals;
  bool action_costs = false;
  /// The problem's goal agenda (pddl::Problem::goal_agenda) as atom ids: stages of
  /// positive goal atoms. Empty when the problem has none, or when one of its atoms is not
  /// a positive atom of the (conjunctive) goal.
  std::vector<std::vector<AtomId>> goal_agenda;
  std::size_t words() const { return (atoms.size() + 63) / 64; }
};

/// Grounds `task` (PddlError for what it cannot represent, e.g. a DNF that explodes).
GroundTask ground(const Task& task);

/// A state: bit i of the vector is atom i.
using State = std::vector<std::uint64_t>;

inline bool testBit(const State& s, AtomId a) {
  return (s[a >> 6] >> (a & 63)) & 1u;
}
inline void setBit(State& s, AtomId a) {
  s[a >> 6] |= std::uint64_t{1} << (a & 63);
}
inline void clearBit(State& s, AtomId a) {
  s[a >> 6] &= ~(std::uint64_t{1} << (a & 63));
}

bool holds(const GroundCondition& condition, const State& state);
/// The initial state as a bitset.
State initialState(const GroundTask& task);
/// The successor of `state` under `op` (conditions evaluated in `state`, then deletes,
/// then adds). The caller checks the precondition.
State apply(const GroundOperator& op, const State& state);

}  // namespace refinery::pddl
