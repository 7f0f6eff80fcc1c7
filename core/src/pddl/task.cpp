#include "refinery/pddl/task.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "parser.h"
#include "refinery/error.h"
#include "sexpr.h"

namespace refinery::pddl {
namespace {

std::string readFile(const std::filesystem::path& path) {
  // A folder opens as a stream that reads nothing: it would pass for an empty file.
  if (std::filesystem::is_directory(path))
    throw PddlError(path.string() + ": is a folder, not a PDDL file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw PddlError(path.string() + ": cannot read the file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

bool isVariable(const std::string& name) {
  return !name.empty() && name[0] == '?';
}

using Scope = std::vector<TypedName>;

}  // namespace

std::string Location::str() const {
  return formatLocation(file, line, column);
}

std::string Atom::str() const {
  std::string out = "(" + predicate;
  for (const auto& a : args) out += " " + a;
  return out + ")";
}

const Predicate* Domain::findPredicate(const std::string& name) const {
  for (const auto& p : predicates)
    if (p.name == name) return &p;
  return nullptr;
}
const Function* Domain::findFunction(const std::string& name) const {
  for (const auto& f : functions)
    if (f.name == name) return &f;
  return nullptr;
}
const Action* Domain::findAction(const std::string& name) const {
  for (const auto& a : actions)
    if (a.name == name) return &a;
  return nullptr;
}
bool Domain::hasRequirement(const std::string& requirement) const {
  return std::find(requirements.begin(), requirements.end(), requirement) != requirements.end();
}

Task Task::fromFiles(const std::filesystem::path& domain_file,
                     const std::filesystem::path& problem_file) {
  return fromStrings(readFile(domain_file), readFile(problem_file), domain_file.string(),
                     problem_file.string());
}

Task Task::fromStrings(const std::string& domain_text, const std::string& problem_text,
                       const std::string& domain_name, const std::string& problem_name) {
  Domain domain = detail::parseDomain(domain_text, domain_name);
  Problem problem = detail::parseProblem(problem_text, problem_name);
  return Task(std::move(domain), std::move(problem));
}

Domain Task::parseDomain(const std::string& text, const std::string& name) {
  return detail::parseDomain(text, name);
}

Task::Task(Domain domain, Problem problem)
    : domain_(std::move(domain)), problem_(std::move(problem)) {
  index();
}

void Task::index() {
  type_parents_.clear();
  type_parents_["object"] = {};
  for (const auto& t : domain_.types) {
    auto& parents = type_parents_[t.name];
    for (const auto& p : t.parent) {
      if (p != t.name) parents.push_back(p);
      type_parents_.emplace(p, std::vector<std::string>{});  // implicitly declared parent
    }
  }
  auto checkType = [&](const TypeRef& type, const Location& where) {
    for (const auto& t : type)
      if (type_parents_.count(t) == 0) detail::fail(where, "unknown type '" + t + "'");
  };
  all_objects_.clear();
  object_type_.clear();
  auto addObjects = [&](const std::vector<TypedName>& list) {
    for (const auto& o : list) {
      const Location& where = o.location;
      checkType(o.type, where);
      if (object_type_.count(o.name) != 0) {
        // IPC problems sometimes repeat a domain constant among the objects; that is fine
        // when the type agrees.
        if (object_type_[o.name] == o.type.front()) continue;
        detail::fail(where, "object '" + o.name + "' is declared twice with different types");
      }
      object_type_[o.name] = o.type.front();
      all_objects_.push_back(o.name);
    }
  };
  addObjects(domain_.constants);

  // Names, arities and variables of every action.
  for (const auto& p : domain_.predicates)
    for (const auto& param : p.parameters) checkType(param.type, p.location);
  for (const auto& f : domain_.functions)
    for (const auto& param : f.parameters) checkType(param.type, f.location);

  auto checkTerms = [&](const std::vector<std::string>& args, const Scope& scope,
                        const Location& where) {
    for (const auto& a : args) {
      if (isVariable(a)) {
        const bool bound = std::any_of(scope.begin(), scope.end(),
                                       [&](const TypedName& v) { return v.name == a; });
        if (!bound) detail::fail(where, "variable " + a + " is not bound here");
      } else if (object_type_.count(a) == 0) {
        detail::fail(where, "unknown object or constant '" + a + "'");
      }
    }
  };
  auto checkLiteral = [&](const Atom& atom, const Scope& scope) {
    checkTerms(atom.args, scope, atom.location);
    if (atom.predicate == "=") return;
    const Predicate* p = domain_.findPredicate(atom.predicate);
    if (p == nullptr) detail::fail(atom.location, "unknown predicate '" + atom.predicate + "'");
    if (p->parameters.size() != atom.args.size())
      detail::fail(atom.location, "predicate '" + atom.predicate + "' takes " +
                                      std::to_string(p->parameters.size()) + " argument(s), " +
                                      std::to_string(atom.args.size()) + " given");
  };
  std::function<void(const Condition&, Scope&)> checkCondition = [&](const Condition& c,
                                                                     Scope& scope) {
    switch (c.kind) {
      case Condition::Kind::Atom:
      case Condition::Kind::Equals: checkLiteral(c.atom, scope); return;
      case Condition::Kind::Forall:
      case Condition::Kind::Exists: {
        for (const auto& v : c.variables) checkType(v.type, c.location);
        Scope inner = scope;
        inner.insert(inner.end(), c.variables.begin(), c.variables.end());
        for (const auto& child : c.children) checkCondition(child, inner);
        return;
      }
      default:
        for (const auto& child : c.children) checkCondition(child, scope);
    }
  };
  std::function<void(const Effect&, Scope&)> checkEffect = [&](const Effect& e, Scope& scope) {
    switch (e.kind) {
      case Effect::Kind::Add:
      case Effect::Kind::Delete: checkLiteral(e.atom, scope); return;
      case Effect::Kind::IncreaseCost:
        if (!e.amount.is_constant) {
          const Function* f = domain_.findFunction(e.amount.function.predicate);
          if (f == nullptr)
            detail::fail(e.amount.function.location,
                         "unknown function '" + e.amount.function.predicate + "'");
          if (f->parameters.size() != e.amount.function.args.size())
            detail::fail(e.amount.function.location, "function '" + f->name + "' takes " +
                                                         std::to_string(f->parameters.size()) +
                                                         " argument(s)");
          checkTerms(e.amount.function.args, scope, e.amount.function.location);
        }
        return;
      case Effect::Kind::Forall: {
        for (const auto& v : e.variables) checkType(v.type, e.location);
        Scope inner = scope;
        inner.insert(inner.end(), e.variables.begin(), e.variables.end());
        for (const auto& child : e.children) checkEffect(child, inner);
        return;
      }
      case Effect::Kind::When: checkCondition(e.condition, scope); break;
      case Effect::Kind::And: break;
    }
    for (const auto& child : e.children) checkEffect(child, scope);
  };
  for (const auto& action : domain_.actions) {
    Scope scope = action.parameters;
    for (const auto& v : scope) checkType(v.type, action.location);
    if (action.precondition) checkCondition(*action.precondition, scope);
    checkEffect(action.effect, scope);
  }
  // The problem's objects only now: the domain may name its constants, not them.
  addObjects(problem_.objects);
  objects_of_type_.clear();
  for (const auto& entry : type_parents_) objects_of_type_[entry.first];
  for (const auto& object : all_objects_) {
    std::set<std::string> seen;
    std::vector<std::string> todo{object_type_[object], "object"};
    while (!todo.empty()) {
      const std::string t = todo.back();
      todo.pop_back();
      if (!seen.insert(t).second) continue;
      objects_of_type_[t].push_back(object);
      for (const auto& p : type_parents_[t]) todo.push_back(p);
    }
  }

  for (const auto& fact : problem_.init) checkAtom(fact, fact.location);
  Scope empty;
  checkCondition(problem_.goal, empty);
}

void Task::checkAtom(const Atom& atom, const Location& where) const {
  const Predicate* p = domain_.findPredicate(atom.predicate);
  if (p == nullptr) detail::fail(where, "unknown predicate '" + atom.predicate + "'");
  if (p->parameters.size() != atom.args.size())
    detail::fail(where, "predicate '" + atom.predicate + "' takes " +
                            std::to_string(p->parameters.size()) + " argument(s), " +
                            std::to_string(atom.args.size()) + " given");
  for (const auto& a : atom.args) {
    if (isVariable(a)) detail::fail(where, "variable " + a + " in a ground fact");
    if (object_type_.count(a) == 0) detail::fail(where, "unknown object '" + a + "'");
  }
}

std::string foldCase(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return name;
}

void Task::addInitFact(const std::string& predicate, const std::vector<std::string>& args) {
  Atom atom;
  atom.predicate = foldCase(predicate);
  for (const std::string& a : args) atom.args.push_back(foldCase(a));
  atom.location = Location{"<added fact " + atom.str() + ">", 0, 0};
  checkAtom(atom, atom.location);
  if (!hasInitFact(atom.predicate, atom.args)) problem_.init.push_back(std::move(atom));
}

void Task::addInitFact(const std::string& fact) {
  const Atom atom = detail::parseAtomText(fact, "<added fact>");
  addInitFact(atom.predicate, atom.args);
}

void Task::addObject(const std::string& name, const std::string& type) {
  const std::string lower = foldCase(name);
  const Location where{"<added object " + lower + ">", 0, 0};
  if (lower.empty() || isVariable(lower)) detail::fail(where, "invalid object name");
  if (object_type_.count(lower) != 0) detail::fail(where, "object '" + lower + "' exists already");
  if (type_parents_.count(type) == 0) detail::fail(where, "unknown type '" + type + "'");
  problem_.objects.push_back(TypedName{lower, TypeRef{type}, where});
  index();
}

bool Task::declaresPredicateOf(const std::string& fact) const {
  return domain_.findPredicate(detail::parseAtomText(fact, "<fact>").predicate) != nullptr;
}

bool Task::hasInitFact(const std::string& predicate, const std::vector<std::string>& args) const {
  return std::any_of(problem_.init.begin(), problem_.init.end(),
                     [&](const Atom& a) { return a.predicate == predicate && a.args == args; });
}

const std::vector<std::string>& Task::objectsOfType(const std::string& type) const {
  static const std::vector<std::string> kNone;
  const auto it = objects_of_type_.find(type);
  return it == objects_of_type_.end() ? kNone : it->second;
}

std::vector<std::string> Task::objectsOfType(const TypeRef& type) const {
  if (type.size() == 1) return objectsOfType(type.front());
  std::vector<std::string> out;
  for (const auto& object : all_objects_)
    if (objectHasType(object, type)) out.push_back(object);
  return out;
}

std::string Task::typeOf(const std::string& object) const {
  const auto it = object_type_.find(object);
  return it == object_type_.end() ? std::string() : it->second;
}

bool Task::objectHasType(const std::string& object, const TypeRef& type) const {
  for (const auto& t : type) {
    const auto& members = objectsOfType(t);
    if (std::find(members.begin(), members.end(), object) != members.end()) return true;
  }
  return false;
}

bool Task::usesActionCosts() const {
  std::function<bool(const Effect&)> has = [&](const Effect& e) {
    if (e.kind == Effect::Kind::IncreaseCost) return true;
    return std::any_of(e.children.begin(), e.children.end(), has);
  };
  return std::any_of(domain_.actions.begin(), domain_.actions.end(),
                     [&](const Action& a) { return has(a.effect); });
}

}  // namespace refinery::pddl
