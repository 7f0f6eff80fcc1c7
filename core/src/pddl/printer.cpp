// PDDL text of a Task, for external planners and for people. Numbers print without
// trailing zeros so that a round trip through the parser gives the same task.
#include <sstream>

#include "refinery/pddl/task.h"

namespace refinery::pddl {
namespace {

std::string typeText(const TypeRef& type) {
  if (type.size() == 1) return type.front();
  std::string out = "(either";
  for (const auto& t : type) out += " " + t;
  return out + ")";
}

std::string numberText(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

std::string toPddl(const std::vector<TypedName>& list) {
  std::string out;
  for (const auto& entry : list) {
    if (!out.empty()) out += " ";
    out += entry.name + " - " + typeText(entry.type);
  }
  return out;
}

std::string toPddl(const Condition& c) {
  auto join = [&](const char* word) {
    std::string out = std::string("(") + word;
    for (const auto& child : c.children) out += " " + toPddl(child);
    return out + ")";
  };
  switch (c.kind) {
    case Condition::Kind::And: return join("and");
    case Condition::Kind::Or: return join("or");
    case Condition::Kind::Not: return join("not");
    case Condition::Kind::Imply: return join("imply");
    case Condition::Kind::Forall:
    case Condition::Kind::Exists:
      return std::string(c.kind == Condition::Kind::Forall ? "(forall (" : "(exists (") +
             toPddl(c.variables) + ") " + toPddl(c.children.front()) + ")";
    case Condition::Kind::Atom:
    case Condition::Kind::Equals: return c.atom.str();
  }
  return "()";
}

std::string toPddl(const Effect& e) {
  switch (e.kind) {
    case Effect::Kind::And: {
      std::string out = "(and";
      for (const auto& child : e.children) out += " " + toPddl(child);
      return out + ")";
    }
    case Effect::Kind::Add: return e.atom.str();
    case Effect::Kind::Delete: return "(not " + e.atom.str() + ")";
    case Effect::Kind::Forall:
      return "(forall (" + toPddl(e.variables) + ") " + toPddl(e.children.front()) + ")";
    case Effect::Kind::When:
      return "(when " + toPddl(e.condition) + " " + toPddl(e.children.front()) + ")";
    case Effect::Kind::IncreaseCost:
      return "(increase (total-cost) " +
             (e.amount.is_constant ? numberText(e.amount.constant) : e.amount.function.str()) + ")";
  }
  return "(and)";
}

std::string Task::domainText() const {
  std::ostringstream out;
  out << "(define (domain " << domain_.name << ")\n";
  std::vector<std::string> requirements = domain_.requirements;
  auto need = [&](const std::string& r) {
    for (const auto& have : requirements)
      if (have == r || (have == ":adl" && r == ":typing")) return;
    requirements.push_back(r);
  };
  if (!domain_.types.empty()) need(":typing");
  if (usesActionCosts()) need(":action-costs");
  if (!requirements.empty()) {
    out << "  (:requirements";
    for (const auto& r : requirements) out << " " << r;
    out << ")\n";
  }
  if (!domain_.types.empty()) {
    out << "  (:types";
    for (const auto& t : domain_.types) out << " " << t.name << " - " << typeText(t.parent);
    out << ")\n";
  }
  if (!domain_.constants.empty()) out << "  (:constants " << toPddl(domain_.constants) << ")\n";
  out << "  (:predicates";
  for (const auto& p : domain_.predicates) {
    out << " (" << p.name << (p.parameters.empty() ? "" : " ") << toPddl(p.parameters) << ")";
  }
  out << ")\n";
  if (!domain_.functions.empty()) {
    out << "  (:functions";
    for (const auto& f : domain_.functions)
      out << " (" << f.name << (f.parameters.empty() ? "" : " ") << toPddl(f.parameters)
          << ") - number";
    out << ")\n";
  }
  for (const auto& a : domain_.actions) {
    out << "  (:action " << a.name << "\n    :parameters (" << toPddl(a.parameters) << ")\n";
    if (a.precondition) out << "    :precondition " << toPddl(*a.precondition) << "\n";
    out << "    :effect " << toPddl(a.effect) << ")\n";
  }
  out << ")\n";
  return out.str();
}

std::string Task::problemText() const {
  std::ostringstream out;
  out << "(define (problem " << problem_.name << ")\n";
  out << "  (:domain " << domain_.name << ")\n";
  if (!problem_.requirements.empty()) {
    out << "  (:requirements";
    for (const auto& r : problem_.requirements) out << " " << r;
    out << ")\n";
  }
  if (!problem_.objects.empty()) out << "  (:objects " << toPddl(problem_.objects) << ")\n";
  out << "  (:init";
  for (const auto& fact : problem_.init) out << "\n    " << fact.str();
  for (const auto& value : problem_.function_values)
    out << "\n    (= " << value.term.str() << " " << numberText(value.value) << ")";
  out << ")\n";
  out << "  (:goal " << toPddl(problem_.goal) << ")\n";
  if (problem_.minimize_total_cost) out << "  (:metric minimize (total-cost))\n";
  out << ")\n";
  return out.str();
}

}  // namespace refinery::pddl
