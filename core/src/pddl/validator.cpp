// The plan validator works on the lifted syntax tree with string atoms, on purpose sharing
// nothing with the grounding, so that it checks the planners rather than repeating them.
#include "refinery/pddl/validator.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <sstream>

#include "refinery/error.h"
#include "refinery/pddl/task.h"
#include "sexpr.h"

namespace refinery::pddl {
namespace {

using Binding = std::map<std::string, std::string>;

std::string bound(const std::string& term, const Binding& b) {
  const auto it = b.find(term);
  return it == b.end() ? term : it->second;
}

std::string groundText(const Atom& atom, const Binding& b) {
  std::string out = "(" + atom.predicate;
  for (const auto& a : atom.args) out += " " + bound(a, b);
  return out + ")";
}

class Simulator {
 public:
  explicit Simulator(const Task& task) : task_(task) {
    for (const auto& fact : task.problem().init) state_.insert(fact.str());
    for (const auto& v : task.problem().function_values) values_[v.term.str()] = v.value;
  }

  /// Whether `c` holds; when not, `why` says which part fails.
  bool holds(const Condition& c, Binding& b, std::string& why) const {
    switch (c.kind) {
      case Condition::Kind::Atom: {
        const std::string text = groundText(c.atom, b);
        if (state_.count(text) != 0) return true;
        why = text + " does not hold";
        return false;
      }
      case Condition::Kind::Equals: {
        const std::string x = bound(c.atom.args[0], b);
        const std::string y = bound(c.atom.args[1], b);
        if (x == y) return true;
        why = "(= " + x + " " + y + ") does not hold";
        return false;
      }
      case Condition::Kind::Not: {
        std::string inner;
        if (!holds(c.children[0], b, inner)) return true;
        why = "(not " + describe(c.children[0], b) + ") does not hold";
        return false;
      }
      case Condition::Kind::And:
        for (const auto& child : c.children)
          if (!holds(child, b, why)) return false;
        return true;
      case Condition::Kind::Or:
        for (const auto& child : c.children) {
          std::string ignored;
          if (holds(child, b, ignored)) return true;
        }
        why = "no alternative of " + describe(c, b) + " holds";
        return false;
      case Condition::Kind::Imply: {
        std::string ignored;
        if (!holds(c.children[0], b, ignored)) return true;
        if (holds(c.children[1], b, why)) return true;
        why = describe(c, b) + " does not hold: " + why;
        return false;
      }
      case Condition::Kind::Forall:
      case Condition::Kind::Exists: {
        const bool universal = c.kind == Condition::Kind::Forall;
        std::string failure;
        std::string witness;
        const bool found = assign(c.variables, 0, b, [&] {
          std::string inner;
          const bool ok = holds(c.children[0], b, inner);
          if (universal && !ok) {
            failure = inner;
            for (const auto& v : c.variables)
              witness += (witness.empty() ? "" : ", ") + v.name + " = " + b[v.name];
          }
          return universal ? !ok : ok;
        });
        for (const auto& v : c.variables) b.erase(v.name);
        if (universal && found) {
          why = "(forall ...) fails for " + witness + ": " + failure;
          return false;
        }
        if (!universal && !found) {
          why = "no binding satisfies " + describe(c, b);
          return false;
        }
        return true;
      }
    }
    return false;
  }

  /// Runs `f` for every assignment of `vars`; stops (returning true) when f returns true.
  template <class F>
  bool assign(const std::vector<TypedName>& vars, std::size_t k, Binding& b, F&& f) const {
    if (k == vars.size()) return f();
    for (const auto& o : task_.objectsOfType(vars[k].type)) {
      b[vars[k].name] = o;
      if (assign(vars, k + 1, b, f)) return true;
    }
    return false;
  }

  std::string describe(const Condition& c, const Binding& b) const {
    Condition copy = c;
    substitute(copy, b);
    return toPddl(copy);
  }

  static void substitute(Condition& c, const Binding& b) {
    Binding inner = b;
    for (const auto& v : c.variables) inner.erase(v.name);
    for (auto& a : c.atom.args) a = bound(a, inner);
    for (auto& child : c.children) substitute(child, inner);
  }

  /// Collects the effect's changes against the current (old) state; false with `why`
  /// when a cost is undefined.
  bool collect(const Effect& e, Binding& b, std::set<std::string>& adds,
               std::set<std::string>& dels, double& cost, std::string& why) const {
    switch (e.kind) {
      case Effect::Kind::Add: adds.insert(groundText(e.atom, b)); return true;
      case Effect::Kind::Delete: dels.insert(groundText(e.atom, b)); return true;
      case Effect::Kind::IncreaseCost: {
        if (e.amount.is_constant) {
          cost += e.amount.constant;
          return true;
        }
        const std::string term = groundText(e.amount.function, b);
        const auto it = values_.find(term);
        if (it == values_.end()) {
          why = "the cost " + term + " is undefined";
          return false;
        }
        cost += it->second;
        return true;
      }
      case Effect::Kind::Forall: {
        bool ok = true;
        assign(e.variables, 0, b, [&] {
          ok = collect(e.children[0], b, adds, dels, cost, why);
          return !ok;
        });
        for (const auto& v : e.variables) b.erase(v.name);
        return ok;
      }
      case Effect::Kind::When: {
        std::string ignored;
        if (!holds(e.condition, b, ignored)) return true;
        return collect(e.children[0], b, adds, dels, cost, why);
      }
      case Effect::Kind::And:
        for (const auto& child : e.children)
          if (!collect(child, b, adds, dels, cost, why)) return false;
        return true;
    }
    return true;
  }

  void change(const std::set<std::string>& adds, const std::set<std::string>& dels) {
    for (const auto& d : dels) state_.erase(d);
    for (const auto& a : adds) state_.insert(a);
  }

 private:
  const Task& task_;
  std::set<std::string> state_;
  std::map<std::string, double> values_;
};

}  // namespace

PlanValidation validatePlan(const Task& task, const std::vector<PlanStep>& plan) {
  PlanValidation result;
  Simulator sim(task);
  const bool costs = task.usesActionCosts();
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const PlanStep& step = plan[i];
    const std::string prefix = "step " + std::to_string(i) + " " + step.toString() + ": ";
    result.failed_step = i;
    const Action* action = task.domain().findAction(step.action);
    if (action == nullptr) {
      result.message = prefix + "unknown action '" + step.action + "'";
      return result;
    }
    if (action->parameters.size() != step.arguments.size()) {
      result.message = prefix + "action '" + step.action + "' takes " +
                       std::to_string(action->parameters.size()) + " argument(s), " +
                       std::to_string(step.arguments.size()) + " given";
      return result;
    }
    Binding b;
    for (std::size_t k = 0; k < step.arguments.size(); ++k) {
      const std::string& arg = step.arguments[k];
      const TypedName& param = action->parameters[k];
      if (task.typeOf(arg).empty()) {
        result.message = prefix + "unknown object '" + arg + "'";
        return result;
      }
      if (!task.objectHasType(arg, param.type)) {
        result.message = prefix + "'" + arg + "' is not of the type of " + param.name;
        return result;
      }
      b[param.name] = arg;
    }
    std::string why;
    if (action->precondition && !sim.holds(*action->precondition, b, why)) {
      result.message = prefix + "precondition " + why;
      return result;
    }
    std::set<std::string> adds;
    std::set<std::string> dels;
    double cost = 0.0;
    if (!sim.collect(action->effect, b, adds, dels, cost, why)) {
      result.message = prefix + why;
      return result;
    }
    sim.change(adds, dels);
    result.cost += costs ? cost : 1.0;
  }
  result.failed_step = plan.size();
  Binding none;
  std::string why;
  if (!sim.holds(task.problem().goal, none, why)) {
    result.message = "the goal is not reached: " + why;
    return result;
  }
  result.valid = true;
  return result;
}

std::vector<PlanStep> parsePlan(const std::string& text, const std::string& source) {
  std::vector<PlanStep> plan;
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    const std::size_t comment = line.find(';');
    if (comment != std::string::npos) line.resize(comment);
    const std::size_t open = line.find('(');
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (open == std::string::npos)
      detail::fail(Location{source, number, static_cast<int>(first) + 1},
                   "expected a plan step such as (action arg ...)");
    // A time stamp "0.000:" may precede the step.
    const std::string before = line.substr(first, open - first);
    if (!before.empty() && before.find_first_not_of("0123456789.: \t") != std::string::npos)
      detail::fail(Location{source, number, static_cast<int>(first) + 1},
                   "unexpected text before the step");
    const std::size_t close = line.find(')', open);
    if (close == std::string::npos)
      detail::fail(Location{source, number, static_cast<int>(open) + 1}, "'(' is never closed");
    std::istringstream words(line.substr(open + 1, close - open - 1));
    PlanStep step;
    std::string word;
    while (words >> word) {
      std::transform(word.begin(), word.end(), word.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (step.action.empty())
        step.action = word;
      else
        step.arguments.push_back(word);
    }
    if (step.action.empty())
      detail::fail(Location{source, number, static_cast<int>(open) + 1}, "empty plan step");
    plan.push_back(std::move(step));
  }
  return plan;
}

}  // namespace refinery::pddl
