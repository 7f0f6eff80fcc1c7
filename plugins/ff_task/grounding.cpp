// Grounding by relaxed reachability. The task is first numbered and its schemas compiled
// (lifted_task.cpp). Phase 1 iterates to a fixpoint over the atoms that are reachable
// when deletes and negative fluent literals are ignored, enumerating each schema's
// parameters by joining its top-level positive atoms with the reached atoms, so
// unreachable actions are never built (reachability.cpp). Phase 2 instantiates the
// reached actions exactly: static atoms, equality and quantifiers are evaluated away and
// the remaining formula is brought to DNF (instantiation.cpp, clauses.cpp).
#include "ff_task/grounding.h"

#include <string>
#include <unordered_map>

#include "refinery/pddl/task.h"

#include "ff_task/instantiation.h"
#include "ff_task/lifted_task.h"
#include "ff_task/reachability.h"

namespace refinery::pddl {

namespace {

/// The problem's goal agenda by atom id; none unless every atom of it is a positive atom
/// of the ground goal (a disjunctive goal, compiled into a goal atom, has no agenda).
std::vector<std::vector<AtomId>> groundAgenda(const Problem& problem, const GroundTask& task) {
  if (problem.goal_agenda.empty()) return {};
  std::unordered_map<std::string, AtomId> goal_atoms;
  for (AtomId a : task.goal.positive) goal_atoms.emplace(task.atoms[a], a);
  std::vector<std::vector<AtomId>> stages;
  for (const auto& stage : problem.goal_agenda) {
    std::vector<AtomId>& ids = stages.emplace_back();
    for (const Atom& atom : stage) {
      const auto it = goal_atoms.find(atom.str());
      if (it == goal_atoms.end()) return {};
      ids.push_back(it->second);
    }
  }
  return stages;
}

}  // namespace

GroundTask ground(const Task& task) {
  ff_detail::LiftedTask lifted(task);
  ff_detail::Reachability reached(lifted);
  reached.run();
  GroundTask out = ff_detail::instantiate(lifted, reached);
  out.goal_agenda = groundAgenda(task.problem(), out);
  return out;
}

bool holds(const GroundCondition& condition, const State& state) {
  for (AtomId a : condition.positive)
    if (!testBit(state, a)) return false;
  for (AtomId a : condition.negative)
    if (testBit(state, a)) return false;
  return true;
}

State initialState(const GroundTask& task) {
  State s(task.words(), 0);
  for (AtomId a : task.init) setBit(s, a);
  return s;
}

State apply(const GroundOperator& op, const State& state) {
  State next = state;
  // Conditions are evaluated in the old state; all deletes happen before all adds.
  for (const auto& e : op.effects)
    if (holds(e.condition, state))
      for (AtomId a : e.del) clearBit(next, a);
  for (const auto& e : op.effects)
    if (holds(e.condition, state))
      for (AtomId a : e.add) setBit(next, a);
  return next;
}

}  // namespace refinery::pddl
