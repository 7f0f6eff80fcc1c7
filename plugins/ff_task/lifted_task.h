#pragma once
/// @file
/// Private to the grounder (grounding.cpp): the task in numbered form. Objects,
/// predicates and functions get ids; an action schema's parameters and quantified
/// variables get binding slots; conditions and effects become CCond / CEff trees over
/// those ids. The relaxed reachability (reachability.h) and the exact instantiation
/// (instantiation.h) both work on this form.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "refinery/pddl/ast.h"

namespace refinery::pddl {
class Task;
}

namespace refinery::pddl::ff_detail {

/// Throws PddlError "file:line:column: message".
[[noreturn]] void failAt(const Location& where, const std::string& message);

/// A ground atom, function term or action binding: the predicate / function / schema id
/// followed by object ids.
using Key = std::vector<int>;
struct KeyHash {
  std::size_t operator()(const Key& key) const {
    std::uint64_t h = 1469598103934665603ull;
    for (int x : key) {
      h ^= static_cast<std::uint32_t>(x);
      h *= 1099511628211ull;
    }
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

/// A term: >= 0 an object id, < 0 the variable slot -(t+1).
inline int slotTerm(int slot) {
  return -(slot + 1);
}

/// The object a term denotes under `binding`.
inline int resolve(int t, const std::vector<int>& binding) {
  return t >= 0 ? t : binding[-t - 1];
}

/// Calls f for every assignment of `slots` from `domains`; stops when f returns true.
template <class F>
bool anyAssignment(const std::vector<int>& slots,
                   const std::vector<const std::vector<int>*>& domains, std::vector<int>& binding,
                   std::size_t k, F&& f) {
  if (k == slots.size()) return f();
  for (int o : *domains[k]) {
    binding[slots[k]] = o;
    if (anyAssignment(slots, domains, binding, k + 1, f)) return true;
  }
  return false;
}

/// A compiled condition (the shape of Condition, with ids and slots).
struct CCond {
  Condition::Kind kind = Condition::Kind::And;
  int pred = -1;
  std::vector<int> terms;
  std::vector<int> slots;                        // quantified variables
  std::vector<const std::vector<int>*> domains;  // their candidate objects
  std::vector<CCond> children;
};

/// A compiled effect (the shape of Effect, with ids and slots).
struct CEff {
  Effect::Kind kind = Effect::Kind::And;
  int pred = -1;
  std::vector<int> terms;
  std::vector<int> slots;
  std::vector<const std::vector<int>*> domains;
  CCond condition;
  std::vector<CEff> children;
  bool cost_constant = true;
  double cost_value = 0.0;
  int function = -1;
  std::vector<int> function_terms;
  Location location;
};

/// A compiled action schema. Slots [0, num_params) are its parameters, the rest its
/// quantified variables.
struct Schema {
  const Action* action = nullptr;
  int num_params = 0;
  int num_slots = 0;
  std::vector<const std::vector<int>*> param_domains;
  std::vector<const std::vector<char>*> param_allowed;
  bool has_pre = false;
  CCond pre;
  CEff eff;
  /// The precondition's top-level positive atoms, in the order the reachability joins them.
  std::vector<const CCond*> join;
  bool conditional_adds = false;
};

/// The task in numbered form. Not copyable: schemas point into the type domains and
/// into themselves.
struct LiftedTask {
  explicit LiftedTask(const Task& task);
  LiftedTask(const LiftedTask&) = delete;
  LiftedTask& operator=(const LiftedTask&) = delete;

  /// Compiles `c`; its quantified variables get slots from `slots` on (which advances).
  CCond compileCondition(const Condition& c, std::map<std::string, int> scope, int& slots);

  const Task& task;
  std::map<std::string, int> object_id;
  std::vector<std::string> object_names;
  std::map<std::string, int> pred_id;
  std::vector<const Predicate*> preds;
  std::map<std::string, int> function_id;
  std::unordered_map<Key, double, KeyHash> function_value;
  /// No action adds or deletes the predicate.
  std::vector<bool> is_static;
  std::vector<Key> init_facts;  ///< the initial state's atoms, in the problem's order
  std::map<TypeRef, std::vector<int>> type_domains;
  std::map<TypeRef, std::vector<char>> type_allowed;
  std::vector<Schema> schemas;

 private:
  void numberSymbols();
  void readInitialState();
  const std::vector<int>* domainOf(const TypeRef& type);
  int term(const std::string& name, const std::map<std::string, int>& scope) const;
  CEff compileEffect(const Effect& e, std::map<std::string, int> scope, int& slots,
                     bool& conditional, bool under_when);
  void compileSchema(const Action& action, Schema& s);
};

}  // namespace refinery::pddl::ff_detail
