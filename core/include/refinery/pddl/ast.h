#pragma once
/// @file
/// The typed syntax tree of a PDDL domain and problem, as parsed (names in lower case).
/// It keeps source locations so that later stages (grounding, validation, the interface
/// layer) can point at the text they complain about.

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace refinery::pddl {

/// Where a syntax element starts: file (or the name given to a string), line, column.
struct Location {
  std::string file;
  int line = 0;
  int column = 0;
  /// "file:line:column", the prefix of every PDDL error message.
  std::string str() const;
};

/// A type reference: one type name, or the alternatives of `(either t1 t2 ...)`.
using TypeRef = std::vector<std::string>;

/// A name with its type, e.g. a parameter `?x - block` or an object `b1 - block`.
struct TypedName {
  std::string name;
  TypeRef type{"object"};
  Location location;
};

/// `(predicate arg ...)`; arguments are objects, constants or variables (starting with '?').
struct Atom {
  std::string predicate;
  std::vector<std::string> args;
  Location location;
  bool operator==(const Atom& other) const {
    return predicate == other.predicate && args == other.args;
  }
  /// "(predicate arg ...)".
  std::string str() const;
};

/// A goal description (precondition, effect condition, goal).
struct Condition {
  enum class Kind { And, Or, Not, Imply, Forall, Exists, Atom, Equals };
  Kind kind = Kind::And;
  /// For Atom; for Equals the two terms are atom.args and atom.predicate is "=".
  Atom atom;
  /// For Forall and Exists.
  std::vector<TypedName> variables;
  /// And/Or: the operands (empty And = true, empty Or = false); Not: one; Imply: two.
  std::vector<Condition> children;
  Location location;
};

/// The amount of an `increase (total-cost) ...`: a number or a static function term.
struct CostExpression {
  bool is_constant = true;
  double constant = 0.0;
  Atom function;  ///< when !is_constant, e.g. (road-length ?from ?to)
};

/// An effect.
struct Effect {
  enum class Kind { And, Add, Delete, Forall, When, IncreaseCost };
  Kind kind = Kind::And;
  Atom atom;                         ///< Add, Delete
  std::vector<TypedName> variables;  ///< Forall
  Condition condition;               ///< When
  std::vector<Effect> children;      ///< And: operands; Forall, When: one
  CostExpression amount;             ///< IncreaseCost
  Location location;
};

struct Predicate {
  std::string name;
  std::vector<TypedName> parameters;
  Location location;
};

/// A numeric function of :action-costs, e.g. (total-cost) or (road-length ?a ?b - location).
struct Function {
  std::string name;
  std::vector<TypedName> parameters;
  Location location;
};

struct Action {
  std::string name;
  std::vector<TypedName> parameters;
  std::optional<Condition> precondition;  ///< none = always applicable
  Effect effect;
  Location location;
};

/// One `(:types ...)` entry: a type and its parent(s) ("object" when none is given).
struct TypeDeclaration {
  std::string name;
  TypeRef parent{"object"};
};

struct Domain {
  std::string name;
  std::string file;                       ///< the file (or string name) it was parsed from
  std::vector<std::string> requirements;  ///< as written, e.g. ":typing"
  std::vector<TypeDeclaration> types;
  std::vector<TypedName> constants;
  std::vector<Predicate> predicates;
  std::vector<Function> functions;
  std::vector<Action> actions;

  const Predicate* findPredicate(const std::string& name) const;
  const Function* findFunction(const std::string& name) const;
  const Action* findAction(const std::string& name) const;
  bool hasRequirement(const std::string& requirement) const;
};

/// `(= (function args) value)` in the initial state.
struct FunctionValue {
  Atom term;
  double value = 0.0;
};

struct Problem {
  std::string name;
  std::string domain_name;
  std::string file;
  std::vector<std::string> requirements;
  std::vector<TypedName> objects;
  std::vector<Atom> init;
  std::vector<FunctionValue> function_values;
  Condition goal;
  /// `(:metric minimize (total-cost))` was given.
  bool minimize_total_cost = false;
  /// A hint a domain may give with a conjunctive goal (not PDDL; no text carries it): the
  /// goal's atoms in stages, in the order they are best reached, e.g. a tower bottom up.
  /// A planner may reach them stage by stage, as FF's goal agenda does (the `ff` planner's
  /// `goal_agenda`); any other planner ignores it. Empty: none.
  std::vector<std::vector<Atom>> goal_agenda;
};

/// `name` as PDDL reads it: names are case-insensitive, and the parser, the problem builder
/// and the task keep them lower-case.
std::string foldCase(std::string name);

/// PDDL text of a condition or an effect (one line).
std::string toPddl(const Condition& condition);
std::string toPddl(const Effect& effect);
std::string toPddl(const std::vector<TypedName>& list);

}  // namespace refinery::pddl
