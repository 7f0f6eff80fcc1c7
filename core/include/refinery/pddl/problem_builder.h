#pragma once
/// @file
/// refinery::pddl::ProblemBuilder: a PDDL problem built in code, as a domain states its
/// problems (DomainProblem::pddlProblem) without writing PDDL text for core to parse again.

#include <string>
#include <utility>
#include <vector>

#include "refinery/pddl/ast.h"

namespace refinery::pddl {

/// Objects, initial facts and goal atoms, in the order they are added (which is the order
/// the parser would have read them in). PDDL names are case-insensitive: the builder keeps
/// every name lower-case, as the parser does, so that facts and plans read the same either
/// way. Nothing is checked here: pddl::Task checks the problem against its domain.
class ProblemBuilder {
 public:
  /// `file`: what messages name as the problem's source, e.g. "generated problem (tower)".
  ProblemBuilder(const std::string& name, const std::string& domain_name, std::string file);

  /// Objects `names` of `type`; none is nothing (an empty `- type` line is not PDDL).
  ProblemBuilder& objects(const std::vector<std::string>& names, const std::string& type);
  /// `(predicate args...)` in the initial state.
  ProblemBuilder& fact(const std::string& predicate, const std::vector<std::string>& args);
  /// `(predicate args...)` in the goal, which is the conjunction of every goal atom.
  ProblemBuilder& goal(const std::string& predicate, const std::vector<std::string>& args);
  /// Appends a stage to the goal agenda (Problem::goal_agenda): goal atoms, each
  /// `{predicate, args}`, to be reached after those of the stages before.
  ProblemBuilder& goalStage(
      const std::vector<std::pair<std::string, std::vector<std::string>>>& atoms);

  const Problem& problem() const { return problem_; }

 private:
  Atom atom(const std::string& predicate, const std::vector<std::string>& args) const;

  Problem problem_;
};

}  // namespace refinery::pddl
