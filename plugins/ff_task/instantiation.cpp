// Phase 2 of the grounding: exact instantiation (see instantiation.h).
#include "ff_task/instantiation.h"

#include <algorithm>
#include <string>
#include <unordered_map>

#include "ff_task/clauses.h"
#include "refinery/pddl/task.h"

namespace refinery::pddl::ff_detail {
namespace {

class Instantiator {
 public:
  Instantiator(LiftedTask& lifted, Reachability& reached) : lifted_(lifted), reached_(reached) {}

  GroundTask run() {
    GroundTask out;
    out.action_costs = lifted_.task.usesActionCosts();
    numberAtoms(out);
    for (const Key& key : reached_.bindings()) instantiateBinding(key, out);
    compileGoal(out);
    return out;
  }

 private:
  /// The reached fluent atoms get ids (by predicate, then in the order reached), and
  /// the initial state is expressed in them.
  void numberAtoms(GroundTask& out) {
    for (std::size_t p = 0; p < lifted_.preds.size(); ++p) {
      if (lifted_.is_static[p]) continue;
      const std::size_t arity = lifted_.preds[p]->parameters.size();
      const std::vector<int>& tuples = reached_.tuples(static_cast<int>(p));
      for (std::size_t i = 0; i < reached_.tupleCount(static_cast<int>(p)); ++i) {
        Key key{static_cast<int>(p)};
        std::string name = "(" + lifted_.preds[p]->name;
        for (std::size_t j = 0; j < arity; ++j) {
          const int o = tuples[i * arity + j];
          key.push_back(o);
          name += " " + lifted_.object_names[o];
        }
        atom_id_[key] = static_cast<AtomId>(out.atoms.size());
        out.atoms.push_back(name + ")");
      }
    }
    for (const Key& key : lifted_.init_facts) {
      const auto it = atom_id_.find(key);
      if (it != atom_id_.end()) out.init.push_back(it->second);
    }
    std::sort(out.init.begin(), out.init.end());
    out.init.erase(std::unique(out.init.begin(), out.init.end()), out.init.end());
  }

  /// The operators of one reached binding (schema id, parameters): one per clause of
  /// its precondition that leaves some effect.
  void instantiateBinding(const Key& key, GroundTask& out) {
    const Schema& s = lifted_.schemas[key[0]];
    std::vector<int> b(s.num_slots, -1);
    std::copy(key.begin() + 1, key.end(), b.begin());
    std::vector<Clause> pre{Clause{}};
    if (s.has_pre) pre = dnf(build(s.pre, b, true), s.action->location);
    if (pre.empty()) return;
    EffectMap effects;
    double cost = 0.0;
    bool cost_defined = true;
    groundEffects(s.eff, b, {Clause{}}, effects, cost, cost_defined);
    if (!cost_defined) return;
    std::vector<std::string> args;
    for (int p = 0; p < s.num_params; ++p) args.push_back(lifted_.object_names[b[p]]);
    for (const auto& clause : pre) {
      GroundOperator op;
      op.effects = specialise(effects, clause);
      if (op.effects.empty()) continue;  // changes nothing
      op.name = s.action->name;
      op.args = args;
      op.precondition.positive = clause.pos;
      op.precondition.negative = clause.neg;
      op.cost = out.action_costs ? cost : 1.0;
      out.operators.push_back(std::move(op));
    }
  }

  /// The goal: a conjunction as such, a disjunction through a goal atom that a
  /// zero-cost goal operator per clause adds.
  void compileGoal(GroundTask& out) {
    std::vector<int> none;
    CCond goal;
    int slots = 0;
    goal = lifted_.compileCondition(lifted_.task.problem().goal, {}, slots);
    none.assign(slots, -1);
    const auto goal_dnf = dnf(build(goal, none, true), lifted_.task.problem().goal.location);
    if (goal_dnf.empty()) {
      out.goal_impossible = true;
      // Which of a conjunctive goal's atoms are never reached, for the explanation.
      const std::vector<CCond> single{goal};
      const auto& parts = goal.kind == Condition::Kind::And ? goal.children : single;
      for (const CCond& part : parts) {
        if (part.kind != Condition::Kind::Atom || !dnf(build(part, none, true), {}).empty())
          continue;
        std::string atom = "(" + lifted_.preds[part.pred]->name;
        for (int t : part.terms) atom += " " + lifted_.object_names[resolve(t, none)];
        out.unreachable_goals.push_back(atom + ")");
      }
    } else if (goal_dnf.size() == 1) {
      out.goal.positive = goal_dnf.front().pos;
      out.goal.negative = goal_dnf.front().neg;
    } else {
      const auto goal_atom = static_cast<AtomId>(out.atoms.size());
      out.atoms.push_back("(goal-reached)");
      for (const auto& clause : goal_dnf) {
        GroundOperator op;
        op.name = "reach-goal";
        op.goal_operator = true;
        op.cost = 0.0;
        op.precondition.positive = clause.pos;
        op.precondition.negative = clause.neg;
        GroundEffect e;
        e.add.push_back(goal_atom);
        op.effects.push_back(e);
        out.operators.push_back(std::move(op));
      }
      out.goal.positive = {goal_atom};
    }
  }

  /// `c` (negated when !positive) under binding `b`: static atoms, equality and
  /// quantifiers evaluated away, atoms that are never reached false.
  GF build(const CCond& c, std::vector<int>& b, bool positive) {
    switch (c.kind) {
      case Condition::Kind::Atom: {
        if (lifted_.is_static[c.pred])
          return constant(reached_.isReached(c.pred, c.terms, b) == positive);
        const auto it = atom_id_.find(scratchKey(c.pred, c.terms, b));
        if (it == atom_id_.end()) return constant(!positive);  // never reachable: false
        GF g;
        g.k = GF::K::Lit;
        g.atom = it->second;
        g.positive = positive;
        return g;
      }
      case Condition::Kind::Equals:
        return constant((resolve(c.terms[0], b) == resolve(c.terms[1], b)) == positive);
      case Condition::Kind::Not: return build(c.children[0], b, !positive);
      case Condition::Kind::And:
      case Condition::Kind::Or: {
        std::vector<GF> parts;
        for (const auto& child : c.children) parts.push_back(build(child, b, positive));
        return combine((c.kind == Condition::Kind::And) == positive, std::move(parts));
      }
      case Condition::Kind::Imply: {
        std::vector<GF> parts;
        parts.push_back(build(c.children[0], b, !positive));
        parts.push_back(build(c.children[1], b, positive));
        return combine(!positive, std::move(parts));
      }
      case Condition::Kind::Forall:
      case Condition::Kind::Exists: {
        std::vector<GF> parts;
        anyAssignment(c.slots, c.domains, b, 0, [&] {
          parts.push_back(build(c.children[0], b, positive));
          return false;
        });
        return combine((c.kind == Condition::Kind::Forall) == positive, std::move(parts));
      }
    }
    return constant(false);
  }

  const Key& scratchKey(int pred, const std::vector<int>& terms, const std::vector<int>& b) {
    scratch_.resize(terms.size() + 1);
    scratch_[0] = pred;
    for (std::size_t i = 0; i < terms.size(); ++i) scratch_[i + 1] = resolve(terms[i], b);
    return scratch_;
  }

  /// Adds the ground effects of `e` under `b` to `out`, each under every clause of
  /// `when` (and of its own condition), and its cost to `cost` (`cost_defined` false
  /// when a cost function has no value).
  void groundEffects(const CEff& e, std::vector<int>& b, const std::vector<Clause>& when,
                     EffectMap& out, double& cost, bool& cost_defined) {
    switch (e.kind) {
      case Effect::Kind::Add:
      case Effect::Kind::Delete: {
        const auto it = atom_id_.find(scratchKey(e.pred, e.terms, b));
        if (it == atom_id_.end()) return;  // a delete of an atom that is never true
        for (const auto& clause : when) {
          GroundEffect& g = out[clause];
          (e.kind == Effect::Kind::Add ? g.add : g.del).push_back(it->second);
        }
        return;
      }
      case Effect::Kind::IncreaseCost: {
        if (e.cost_constant) {
          cost += e.cost_value;
          return;
        }
        Key key{e.function};
        for (int t : e.function_terms) key.push_back(resolve(t, b));
        const auto it = lifted_.function_value.find(key);
        if (it == lifted_.function_value.end()) {
          cost_defined = false;  // undefined value: the action is not applicable
        } else {
          cost += it->second;
        }
        return;
      }
      case Effect::Kind::Forall:
        anyAssignment(e.slots, e.domains, b, 0, [&] {
          for (const auto& child : e.children)
            groundEffects(child, b, when, out, cost, cost_defined);
          return false;
        });
        return;
      case Effect::Kind::When: {
        const auto condition = dnf(build(e.condition, b, true), e.location);
        std::vector<Clause> joined;
        Clause c;
        for (const auto& w : when)
          for (const auto& k : condition)
            if (conjoin(w, k, c)) joined.push_back(c);
        if (joined.empty()) return;
        for (const auto& child : e.children)
          groundEffects(child, b, joined, out, cost, cost_defined);
        return;
      }
      case Effect::Kind::And:
        for (const auto& child : e.children) groundEffects(child, b, when, out, cost, cost_defined);
        return;
    }
  }

  LiftedTask& lifted_;
  Reachability& reached_;
  std::unordered_map<Key, AtomId, KeyHash> atom_id_;
  Key scratch_;
};

}  // namespace

GroundTask instantiate(LiftedTask& lifted, Reachability& reached) {
  return Instantiator(lifted, reached).run();
}

}  // namespace refinery::pddl::ff_detail
