// The task in numbered form: ids for objects, predicates and functions, static
// predicates found, the initial state read, and every action schema compiled.
#include "ff_task/lifted_task.h"

#include <algorithm>
#include <functional>

#include "refinery/error.h"
#include "refinery/pddl/task.h"

namespace refinery::pddl::ff_detail {

void failAt(const Location& where, const std::string& message) {
  throw PddlError(where.str() + ": " + message);
}

LiftedTask::LiftedTask(const Task& t) : task(t) {
  numberSymbols();
  readInitialState();
  // In place: a schema's join list points into its own precondition.
  const Domain& d = task.domain();
  schemas.reserve(d.actions.size());
  for (const auto& a : d.actions) {
    schemas.emplace_back();
    compileSchema(a, schemas.back());
  }
}

void LiftedTask::numberSymbols() {
  const Domain& d = task.domain();
  for (const auto& o : task.objects()) {
    object_id[o] = static_cast<int>(object_names.size());
    object_names.push_back(o);
  }
  for (const auto& p : d.predicates) {
    pred_id[p.name] = static_cast<int>(preds.size());
    preds.push_back(&p);
  }
  for (const auto& f : d.functions) {
    function_id[f.name] = static_cast<int>(function_id.size());
  }
  is_static.assign(preds.size(), true);
  std::function<void(const Effect&)> markFluent = [&](const Effect& e) {
    if (e.kind == Effect::Kind::Add || e.kind == Effect::Kind::Delete)
      is_static[pred_id.at(e.atom.predicate)] = false;
    for (const auto& c : e.children) markFluent(c);
  };
  for (const auto& a : d.actions) markFluent(a.effect);
}

void LiftedTask::readInitialState() {
  for (const auto& fact : task.problem().init) {
    Key key{pred_id.at(fact.predicate)};
    for (const auto& arg : fact.args) key.push_back(object_id.at(arg));
    init_facts.push_back(std::move(key));
  }
  for (const auto& v : task.problem().function_values) {
    const auto it = function_id.find(v.term.predicate);
    if (it == function_id.end()) continue;  // e.g. an undeclared total-cost
    Key key{it->second};
    bool known = true;
    for (const auto& arg : v.term.args) {
      const auto o = object_id.find(arg);
      if (o == object_id.end())
        known = false;
      else
        key.push_back(o->second);
    }
    if (known) function_value[key] = v.value;
  }
}

const std::vector<int>* LiftedTask::domainOf(const TypeRef& type) {
  auto it = type_domains.find(type);
  if (it != type_domains.end()) return &it->second;
  std::vector<int>& ids = type_domains[type];
  std::vector<char>& allowed = type_allowed[type];
  allowed.assign(object_names.size(), 0);
  for (const auto& o : task.objectsOfType(type)) {
    const int id = object_id.at(o);
    if (!allowed[id]) ids.push_back(id);
    allowed[id] = 1;
  }
  return &ids;
}

int LiftedTask::term(const std::string& name, const std::map<std::string, int>& scope) const {
  if (!name.empty() && name[0] == '?') return slotTerm(scope.at(name));
  return object_id.at(name);
}

CCond LiftedTask::compileCondition(const Condition& c, std::map<std::string, int> scope,
                                   int& slots) {
  CCond out;
  out.kind = c.kind;
  switch (c.kind) {
    case Condition::Kind::Atom: out.pred = pred_id.at(c.atom.predicate); [[fallthrough]];
    case Condition::Kind::Equals:
      for (const auto& a : c.atom.args) out.terms.push_back(term(a, scope));
      return out;
    case Condition::Kind::Forall:
    case Condition::Kind::Exists:
      for (const auto& v : c.variables) {
        scope[v.name] = slots;
        out.slots.push_back(slots++);
        out.domains.push_back(domainOf(v.type));
      }
      break;
    default: break;
  }
  for (const auto& child : c.children)
    out.children.push_back(compileCondition(child, scope, slots));
  return out;
}

CEff LiftedTask::compileEffect(const Effect& e, std::map<std::string, int> scope, int& slots,
                               bool& conditional, bool under_when) {
  CEff out;
  out.kind = e.kind;
  out.location = e.location;
  switch (e.kind) {
    case Effect::Kind::Add:
      if (under_when) conditional = true;
      [[fallthrough]];
    case Effect::Kind::Delete:
      out.pred = pred_id.at(e.atom.predicate);
      for (const auto& a : e.atom.args) out.terms.push_back(term(a, scope));
      return out;
    case Effect::Kind::IncreaseCost:
      if (under_when)
        failAt(e.location, "a conditional (increase (total-cost) ...) is not supported");
      out.cost_constant = e.amount.is_constant;
      out.cost_value = e.amount.constant;
      if (!e.amount.is_constant) {
        out.function = function_id.at(e.amount.function.predicate);
        for (const auto& a : e.amount.function.args) out.function_terms.push_back(term(a, scope));
      }
      return out;
    case Effect::Kind::Forall:
      for (const auto& v : e.variables) {
        scope[v.name] = slots;
        out.slots.push_back(slots++);
        out.domains.push_back(domainOf(v.type));
      }
      break;
    case Effect::Kind::When:
      out.condition = compileCondition(e.condition, scope, slots);
      under_when = true;
      break;
    case Effect::Kind::And: break;
  }
  for (const auto& child : e.children)
    out.children.push_back(compileEffect(child, scope, slots, conditional, under_when));
  return out;
}

namespace {

void collectJoin(const CCond& c, std::vector<const CCond*>& out) {
  if (c.kind == Condition::Kind::And) {
    for (const auto& child : c.children) collectJoin(child, out);
  } else if (c.kind == Condition::Kind::Atom) {
    out.push_back(&c);
  }
}

}  // namespace

void LiftedTask::compileSchema(const Action& action, Schema& s) {
  s.action = &action;
  std::map<std::string, int> scope;
  for (const auto& p : action.parameters) {
    scope[p.name] = s.num_params++;
    s.param_domains.push_back(domainOf(p.type));
    s.param_allowed.push_back(&type_allowed.at(p.type));
  }
  int slots = s.num_params;
  if (action.precondition) {
    s.has_pre = true;
    s.pre = compileCondition(*action.precondition, scope, slots);
  }
  s.eff = compileEffect(action.effect, scope, slots, s.conditional_adds, false);
  s.num_slots = slots;
  if (s.has_pre) collectJoin(s.pre, s.join);
  // Static atoms first (their tuples are final), then the ones with more arguments.
  std::stable_sort(s.join.begin(), s.join.end(), [&](const CCond* a, const CCond* b) {
    if (is_static[a->pred] != is_static[b->pred]) return bool(is_static[a->pred]);
    return a->terms.size() > b->terms.size();
  });
}

}  // namespace refinery::pddl::ff_detail
