#pragma once
/// @file
/// refinery::pddl::Task: a parsed PDDL domain plus problem, the input of every TaskPlanner.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "refinery/pddl/ast.h"

namespace refinery::pddl {

/// A domain and a problem that belong together. Built from files or strings (PddlError
/// naming file:line:column on bad input, including requirements it does not support);
/// the interface layer adds learned facts with addInitFact(); domainText()/problemText()
/// print it back as PDDL (for external planners).
///
/// Supported: :strips :typing (hierarchies, either, constants) :negative-preconditions
/// :equality :universal-preconditions :existential-preconditions :quantified-preconditions
/// :disjunctive-preconditions :conditional-effects :adl :action-costs.
class Task {
 public:
  /// Reads and checks both files. Throws PddlError (or Error when a file cannot be read).
  static Task fromFiles(const std::filesystem::path& domain_file,
                        const std::filesystem::path& problem_file);
  /// Parses PDDL text; the names are used as "files" in messages.
  static Task fromStrings(const std::string& domain_text, const std::string& problem_text,
                          const std::string& domain_name = "domain.pddl",
                          const std::string& problem_name = "problem.pddl");
  /// Builds from already parsed parts (checks them like the parser does).
  Task(Domain domain, Problem problem);
  /// Parses a domain alone (PddlError naming `name`:line:column on bad input), to make
  /// several tasks of it.
  static Domain parseDomain(const std::string& text, const std::string& name);

  const Domain& domain() const { return domain_; }
  const Problem& problem() const { return problem_; }

  /// Adds `(predicate args...)` to the initial state (no-op when already there). Throws
  /// PddlError for an unknown predicate or object, a wrong arity or a variable.
  void addInitFact(const std::string& predicate, const std::vector<std::string>& args);
  /// The same from text, e.g. "(obstructs can2 gp_can1 can1)".
  void addInitFact(const std::string& fact);
  /// Adds an object of `type` to the problem (PddlError if the name is taken or the type
  /// unknown).
  void addObject(const std::string& name, const std::string& type = "object");
  bool hasInitFact(const std::string& predicate, const std::vector<std::string>& args) const;
  /// Whether the domain declares the predicate of `fact` (written as for addInitFact).
  /// Throws PddlError when the text is not one atom.
  bool declaresPredicateOf(const std::string& fact) const;

  /// Every object and constant, in declaration order (constants first).
  const std::vector<std::string>& objects() const { return all_objects_; }
  /// Objects (and constants) of `type` or any of its subtypes; for `either` the union.
  const std::vector<std::string>& objectsOfType(const std::string& type) const;
  std::vector<std::string> objectsOfType(const TypeRef& type) const;
  /// The declared type of an object or constant ("" when there is none by that name).
  std::string typeOf(const std::string& object) const;
  /// Whether `object` may be bound to a parameter of type `type`.
  bool objectHasType(const std::string& object, const TypeRef& type) const;
  /// Whether an action uses :action-costs (then plan cost = total-cost, else length).
  bool usesActionCosts() const;

  /// PDDL text of the domain and of the problem (with learned facts), parseable again.
  std::string domainText() const;
  std::string problemText() const;

 private:
  void index();
  void checkAtom(const Atom& atom, const Location& where) const;

  Domain domain_;
  Problem problem_;
  std::vector<std::string> all_objects_;
  std::map<std::string, std::string> object_type_;
  std::map<std::string, std::vector<std::string>> type_parents_;
  std::map<std::string, std::vector<std::string>> objects_of_type_;
};

}  // namespace refinery::pddl
