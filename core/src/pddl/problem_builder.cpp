#include "refinery/pddl/problem_builder.h"

namespace refinery::pddl {

ProblemBuilder::ProblemBuilder(const std::string& name, const std::string& domain_name,
                               std::string file) {
  problem_.name = foldCase(name);
  problem_.domain_name = foldCase(domain_name);
  problem_.file = std::move(file);
  problem_.goal.kind = Condition::Kind::And;
}

Atom ProblemBuilder::atom(const std::string& predicate,
                          const std::vector<std::string>& args) const {
  Atom a;
  a.predicate = foldCase(predicate);
  for (const auto& arg : args) a.args.push_back(foldCase(arg));
  a.location.file = problem_.file;
  return a;
}

ProblemBuilder& ProblemBuilder::objects(const std::vector<std::string>& names,
                                        const std::string& type) {
  for (const auto& name : names) {
    TypedName object;
    object.name = foldCase(name);
    object.type = TypeRef{foldCase(type)};
    object.location.file = problem_.file;
    problem_.objects.push_back(std::move(object));
  }
  return *this;
}

ProblemBuilder& ProblemBuilder::fact(const std::string& predicate,
                                     const std::vector<std::string>& args) {
  problem_.init.push_back(atom(predicate, args));
  return *this;
}

ProblemBuilder& ProblemBuilder::goal(const std::string& predicate,
                                     const std::vector<std::string>& args) {
  Condition c;
  c.kind = Condition::Kind::Atom;
  c.atom = atom(predicate, args);
  c.location.file = problem_.file;
  problem_.goal.children.push_back(std::move(c));
  return *this;
}

ProblemBuilder& ProblemBuilder::goalStage(
    const std::vector<std::pair<std::string, std::vector<std::string>>>& atoms) {
  std::vector<Atom> stage;
  for (const auto& [predicate, args] : atoms) stage.push_back(atom(predicate, args));
  problem_.goal_agenda.push_back(std::move(stage));
  return *this;
}

}  // namespace refinery::pddl
