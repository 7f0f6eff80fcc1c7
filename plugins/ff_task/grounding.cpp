// Grounding by relaxed reachability. Phase 1 iterates to a fixpoint over the atoms that
// are reachable when deletes and negative fluent literals are ignored, enumerating each
// schema's parameters by joining its top-level positive atoms with the reached atoms (so
// unreachable actions are never built). Phase 2 instantiates the reached actions exactly:
// static atoms, equality and quantifiers are evaluated away and the remaining formula is
// brought to DNF.
#include "ff_task/grounding.h"

#include <algorithm>
#include <functional>
#include <iterator>
#include <map>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "refinery/error.h"
#include "refinery/pddl/task.h"

namespace refinery::pddl {

namespace {

/// Throws PddlError "file:line:column: message".
[[noreturn]] void failAt(const Location& where, const std::string& message) {
  throw PddlError(where.str() + ": " + message);
}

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
int slotTerm(int slot) {
  return -(slot + 1);
}

struct CCond {
  Condition::Kind kind = Condition::Kind::And;
  int pred = -1;
  std::vector<int> terms;
  std::vector<int> slots;                        // quantified variables
  std::vector<const std::vector<int>*> domains;  // their candidate objects
  std::vector<CCond> children;
};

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

struct Schema {
  const Action* action = nullptr;
  int num_params = 0;
  int num_slots = 0;
  std::vector<const std::vector<int>*> param_domains;
  std::vector<const std::vector<char>*> param_allowed;
  bool has_pre = false;
  CCond pre;
  CEff eff;
  std::vector<const CCond*> join;
  bool conditional_adds = false;
};

/// A ground formula in negation normal form.
struct GF {
  enum class K { True, False, Lit, And, Or };
  K k = K::True;
  AtomId atom = 0;
  bool positive = true;
  std::vector<GF> ch;
};

struct Clause {
  std::vector<AtomId> pos;
  std::vector<AtomId> neg;
  bool operator<(const Clause& o) const { return std::tie(pos, neg) < std::tie(o.pos, o.neg); }
};

bool sortedContains(const std::vector<AtomId>& v, AtomId a) {
  return std::binary_search(v.begin(), v.end(), a);
}

/// Conjunction of two clauses; false when contradictory.
bool conjoin(const Clause& a, const Clause& b, Clause& out) {
  out.pos.clear();
  out.neg.clear();
  std::set_union(a.pos.begin(), a.pos.end(), b.pos.begin(), b.pos.end(),
                 std::back_inserter(out.pos));
  std::set_union(a.neg.begin(), a.neg.end(), b.neg.begin(), b.neg.end(),
                 std::back_inserter(out.neg));
  for (AtomId p : out.pos)
    if (sortedContains(out.neg, p)) return false;
  return true;
}

constexpr std::size_t kMaxClauses = 20000;

class Grounder {
 public:
  explicit Grounder(const Task& task) : task_(task) {}

  GroundTask run() {
    setUp();
    reach();
    return instantiate();
  }

 private:
  // ---- set-up ------------------------------------------------------------------------
  void setUp() {
    const Domain& d = task_.domain();
    for (const auto& o : task_.objects()) {
      object_id_[o] = static_cast<int>(object_names_.size());
      object_names_.push_back(o);
    }
    for (const auto& p : d.predicates) {
      pred_id_[p.name] = static_cast<int>(preds_.size());
      preds_.push_back(&p);
    }
    for (const auto& f : d.functions) {
      function_id_[f.name] = static_cast<int>(function_id_.size());
    }
    is_static_.assign(preds_.size(), true);
    std::function<void(const Effect&)> markFluent = [&](const Effect& e) {
      if (e.kind == Effect::Kind::Add || e.kind == Effect::Kind::Delete)
        is_static_[pred_id_.at(e.atom.predicate)] = false;
      for (const auto& c : e.children) markFluent(c);
    };
    for (const auto& a : d.actions) markFluent(a.effect);
    tuples_.assign(preds_.size(), {});
    tuple_count_.assign(preds_.size(), 0);
    by_arg_.resize(preds_.size());
    for (std::size_t p = 0; p < preds_.size(); ++p)
      by_arg_[p].assign(preds_[p]->parameters.size(),
                        std::vector<std::vector<std::uint32_t>>(object_names_.size()));
    for (const auto& fact : task_.problem().init) {
      Key key{pred_id_.at(fact.predicate)};
      for (const auto& arg : fact.args) key.push_back(object_id_.at(arg));
      addReached(key);
    }
    for (const auto& v : task_.problem().function_values) {
      const auto it = function_id_.find(v.term.predicate);
      if (it == function_id_.end()) continue;  // e.g. an undeclared total-cost
      Key key{it->second};
      bool known = true;
      for (const auto& arg : v.term.args) {
        const auto o = object_id_.find(arg);
        if (o == object_id_.end())
          known = false;
        else
          key.push_back(o->second);
      }
      if (known) function_value_[key] = v.value;
    }
    // In place: a schema's join list points into its own precondition.
    schemas_.reserve(d.actions.size());
    for (const auto& a : d.actions) {
      schemas_.emplace_back();
      compileSchema(a, schemas_.back());
    }
  }

  const std::vector<int>* domainOf(const TypeRef& type) {
    auto it = type_domains_.find(type);
    if (it != type_domains_.end()) return &it->second;
    std::vector<int>& ids = type_domains_[type];
    std::vector<char>& allowed = type_allowed_[type];
    allowed.assign(object_names_.size(), 0);
    for (const auto& o : task_.objectsOfType(type)) {
      const int id = object_id_.at(o);
      if (!allowed[id]) ids.push_back(id);
      allowed[id] = 1;
    }
    return &ids;
  }

  int term(const std::string& name, const std::map<std::string, int>& scope) const {
    if (!name.empty() && name[0] == '?') return slotTerm(scope.at(name));
    return object_id_.at(name);
  }

  CCond compileCondition(const Condition& c, std::map<std::string, int> scope, int& slots) {
    CCond out;
    out.kind = c.kind;
    switch (c.kind) {
      case Condition::Kind::Atom: out.pred = pred_id_.at(c.atom.predicate); [[fallthrough]];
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

  CEff compileEffect(const Effect& e, std::map<std::string, int> scope, int& slots,
                     bool& conditional, bool under_when) {
    CEff out;
    out.kind = e.kind;
    out.location = e.location;
    switch (e.kind) {
      case Effect::Kind::Add:
        if (under_when) conditional = true;
        [[fallthrough]];
      case Effect::Kind::Delete:
        out.pred = pred_id_.at(e.atom.predicate);
        for (const auto& a : e.atom.args) out.terms.push_back(term(a, scope));
        return out;
      case Effect::Kind::IncreaseCost:
        if (under_when)
          failAt(e.location, "a conditional (increase (total-cost) ...) is not supported");
        out.cost_constant = e.amount.is_constant;
        out.cost_value = e.amount.constant;
        if (!e.amount.is_constant) {
          out.function = function_id_.at(e.amount.function.predicate);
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

  static void collectJoin(const CCond& c, std::vector<const CCond*>& out) {
    if (c.kind == Condition::Kind::And) {
      for (const auto& child : c.children) collectJoin(child, out);
    } else if (c.kind == Condition::Kind::Atom) {
      out.push_back(&c);
    }
  }

  void compileSchema(const Action& action, Schema& s) {
    s.action = &action;
    std::map<std::string, int> scope;
    for (const auto& p : action.parameters) {
      scope[p.name] = s.num_params++;
      s.param_domains.push_back(domainOf(p.type));
      s.param_allowed.push_back(&type_allowed_.at(p.type));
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
      if (is_static_[a->pred] != is_static_[b->pred]) return bool(is_static_[a->pred]);
      return a->terms.size() > b->terms.size();
    });
  }

  // ---- phase 1: relaxed reachability ---------------------------------------------------
  bool addReached(const Key& key) {
    if (!reached_.insert(key).second) return false;
    auto& flat = tuples_[key[0]];
    flat.insert(flat.end(), key.begin() + 1, key.end());
    const auto index = static_cast<std::uint32_t>(tuple_count_[key[0]]++);
    auto& by_arg = by_arg_[key[0]];
    for (std::size_t j = 0; j + 1 < key.size(); ++j) by_arg[j][key[j + 1]].push_back(index);
    return true;
  }

  bool isReached(int pred, const std::vector<int>& terms, const std::vector<int>& binding) {
    scratch_.resize(terms.size() + 1);
    scratch_[0] = pred;
    for (std::size_t i = 0; i < terms.size(); ++i)
      scratch_[i + 1] = terms[i] >= 0 ? terms[i] : binding[-terms[i] - 1];
    return reached_.count(scratch_) != 0;
  }

  static int resolve(int t, const std::vector<int>& binding) {
    return t >= 0 ? t : binding[-t - 1];
  }

  /// Calls f for every assignment of `slots` from `domains`; stops when f returns true.
  template <class F>
  static bool anyAssignment(const std::vector<int>& slots,
                            const std::vector<const std::vector<int>*>& domains,
                            std::vector<int>& binding, std::size_t k, F&& f) {
    if (k == slots.size()) return f();
    for (int o : *domains[k]) {
      binding[slots[k]] = o;
      if (anyAssignment(slots, domains, binding, k + 1, f)) return true;
    }
    return false;
  }

  bool relaxedHolds(const CCond& c, std::vector<int>& b, bool positive) {
    switch (c.kind) {
      case Condition::Kind::Atom:
        if (positive) return isReached(c.pred, c.terms, b);
        return is_static_[c.pred] ? !isReached(c.pred, c.terms, b) : true;
      case Condition::Kind::Equals:
        return (resolve(c.terms[0], b) == resolve(c.terms[1], b)) == positive;
      case Condition::Kind::Not: return relaxedHolds(c.children[0], b, !positive);
      case Condition::Kind::And:
      case Condition::Kind::Or: {
        const bool conj = (c.kind == Condition::Kind::And) == positive;
        for (const auto& child : c.children)
          if (relaxedHolds(child, b, positive) != conj) return !conj;
        return conj;
      }
      case Condition::Kind::Imply:
        if (positive)
          return relaxedHolds(c.children[0], b, false) || relaxedHolds(c.children[1], b, true);
        return relaxedHolds(c.children[0], b, true) && relaxedHolds(c.children[1], b, false);
      case Condition::Kind::Forall:
      case Condition::Kind::Exists: {
        const bool universal = (c.kind == Condition::Kind::Forall) == positive;
        const bool found = anyAssignment(c.slots, c.domains, b, 0, [&] {
          return relaxedHolds(c.children[0], b, positive) != universal;
        });
        return universal ? !found : found;
      }
    }
    return false;
  }

  void relaxedEffects(const CEff& e, std::vector<int>& b) {
    switch (e.kind) {
      case Effect::Kind::Add: {
        Key key{e.pred};
        for (int t : e.terms) key.push_back(resolve(t, b));
        if (addReached(key)) changed_ = true;
        return;
      }
      case Effect::Kind::Delete:
      case Effect::Kind::IncreaseCost: return;
      case Effect::Kind::Forall:
        anyAssignment(e.slots, e.domains, b, 0, [&] {
          for (const auto& child : e.children) relaxedEffects(child, b);
          return false;
        });
        return;
      case Effect::Kind::When:
        if (!relaxedHolds(e.condition, b, true)) return;
        break;
      case Effect::Kind::And: break;
    }
    for (const auto& child : e.children) relaxedEffects(child, b);
  }

  void onBinding(std::size_t schema_index, std::vector<int>& b) {
    const Schema& s = schemas_[schema_index];
    for (int p = 0; p < s.num_params; ++p)
      if (!(*s.param_allowed[p])[b[p]]) return;
    if (s.has_pre && !relaxedHolds(s.pre, b, true)) return;
    Key key{static_cast<int>(schema_index)};
    key.insert(key.end(), b.begin(), b.begin() + s.num_params);
    const bool fresh = recorded_set_.insert(key).second;
    if (fresh) recorded_.push_back(key);
    if (fresh || s.conditional_adds) relaxedEffects(s.eff, b);
  }

  void enumerateFree(std::size_t schema_index, std::vector<int>& b, int p) {
    const Schema& s = schemas_[schema_index];
    if (p == s.num_params) {
      onBinding(schema_index, b);
      return;
    }
    if (b[p] >= 0) {
      enumerateFree(schema_index, b, p + 1);
      return;
    }
    for (int o : *s.param_domains[p]) {
      b[p] = o;
      enumerateFree(schema_index, b, p + 1);
    }
    b[p] = -1;
  }

  void join(std::size_t schema_index, std::vector<int>& b, std::size_t k) {
    const Schema& s = schemas_[schema_index];
    if (k == s.join.size()) {
      enumerateFree(schema_index, b, 0);
      return;
    }
    const CCond& atom = *s.join[k];
    const std::size_t arity = atom.terms.size();
    const int pred = atom.pred;
    if (arity == 0) {
      if (tuple_count_[pred] > 0) join(schema_index, b, k + 1);
      return;
    }
    // With an argument already fixed (a constant or a bound variable), only the tuples
    // with that value there are candidates.
    const std::vector<std::uint32_t>* candidates = nullptr;
    for (std::size_t j = 0; j < arity && candidates == nullptr; ++j) {
      const int t = atom.terms[j];
      const int value = t >= 0 ? t : b[-t - 1];
      if (value >= 0) candidates = &by_arg_[pred][j][value];
    }
    std::vector<int> newly;
    // Index loops: the lists grow while this join runs (atoms reached meanwhile).
    for (std::size_t c = 0; c < (candidates != nullptr ? candidates->size() : tuple_count_[pred]);
         ++c) {
      const std::size_t i = candidates != nullptr ? (*candidates)[c] : c;
      bool match = true;
      newly.clear();
      for (std::size_t j = 0; j < arity && match; ++j) {
        const int value = tuples_[pred][i * arity + j];
        const int t = atom.terms[j];
        if (t >= 0) {
          match = t == value;
        } else {
          int& slot = b[-t - 1];
          if (slot < 0) {
            slot = value;
            newly.push_back(-t - 1);
          } else {
            match = slot == value;
          }
        }
      }
      if (match) join(schema_index, b, k + 1);
      for (int slot : newly) b[slot] = -1;
    }
  }

  void reach() {
    do {
      changed_ = false;
      for (std::size_t i = 0; i < schemas_.size(); ++i) {
        std::vector<int> b(schemas_[i].num_slots, -1);
        join(i, b, 0);
      }
    } while (changed_);
  }

  // ---- phase 2: exact instantiation ------------------------------------------------------
  static GF combine(bool conj, std::vector<GF> parts) {
    GF out;
    out.k = conj ? GF::K::And : GF::K::Or;
    const GF::K neutral = conj ? GF::K::True : GF::K::False;
    const GF::K absorbing = conj ? GF::K::False : GF::K::True;
    for (auto& p : parts) {
      if (p.k == neutral) continue;
      if (p.k == absorbing) {
        GF a;
        a.k = absorbing;
        return a;
      }
      if (p.k == out.k) {
        for (auto& c : p.ch) out.ch.push_back(std::move(c));
      } else {
        out.ch.push_back(std::move(p));
      }
    }
    if (out.ch.empty()) {
      GF n;
      n.k = neutral;
      return n;
    }
    if (out.ch.size() == 1) return std::move(out.ch.front());
    return out;
  }

  static GF constant(bool value) {
    GF g;
    g.k = value ? GF::K::True : GF::K::False;
    return g;
  }

  GF build(const CCond& c, std::vector<int>& b, bool positive) {
    switch (c.kind) {
      case Condition::Kind::Atom: {
        if (is_static_[c.pred]) return constant(isReached(c.pred, c.terms, b) == positive);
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

  std::vector<Clause> dnf(const GF& g, const Location& where) {
    switch (g.k) {
      case GF::K::True: return {Clause{}};
      case GF::K::False: return {};
      case GF::K::Lit: {
        Clause c;
        (g.positive ? c.pos : c.neg).push_back(g.atom);
        return {c};
      }
      case GF::K::Or: {
        std::vector<Clause> out;
        for (const auto& child : g.ch) {
          auto part = dnf(child, where);
          out.insert(out.end(), part.begin(), part.end());
          if (out.size() > kMaxClauses) tooBig(where);
        }
        return out;
      }
      case GF::K::And: {
        std::vector<Clause> out{Clause{}};
        Clause joined;
        for (const auto& child : g.ch) {
          const auto part = dnf(child, where);
          std::vector<Clause> next;
          for (const auto& a : out)
            for (const auto& p : part)
              if (conjoin(a, p, joined)) next.push_back(joined);
          if (next.size() > kMaxClauses) tooBig(where);
          out = std::move(next);
          if (out.empty()) break;
        }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end(),
                              [](const Clause& x, const Clause& y) {
                                return x.pos == y.pos && x.neg == y.neg;
                              }),
                  out.end());
        return out;
      }
    }
    return {};
  }

  [[noreturn]] static void tooBig(const Location& where) {
    failAt(where, "the condition has more than " + std::to_string(kMaxClauses) +
                      " disjuncts after grounding (too complex to compile)");
  }

  using EffectMap = std::map<Clause, GroundEffect>;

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
        const auto it = function_value_.find(key);
        if (it == function_value_.end()) {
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

  /// The effects of an operator whose precondition is `pre`: conditions simplified by
  /// what the precondition guarantees, contradicted ones dropped, equal ones merged.
  static std::vector<GroundEffect> specialise(const EffectMap& effects, const Clause& pre) {
    std::map<Clause, GroundEffect> merged;
    for (const auto& [condition, effect] : effects) {
      Clause rest;
      bool possible = true;
      for (AtomId p : condition.pos) {
        if (sortedContains(pre.neg, p)) possible = false;
        if (!sortedContains(pre.pos, p)) rest.pos.push_back(p);
      }
      for (AtomId n : condition.neg) {
        if (sortedContains(pre.pos, n)) possible = false;
        if (!sortedContains(pre.neg, n)) rest.neg.push_back(n);
      }
      if (!possible) continue;
      GroundEffect& g = merged[rest];
      g.condition.positive = rest.pos;
      g.condition.negative = rest.neg;
      g.add.insert(g.add.end(), effect.add.begin(), effect.add.end());
      g.del.insert(g.del.end(), effect.del.begin(), effect.del.end());
    }
    std::vector<GroundEffect> out;
    for (auto& [condition, g] : merged) {
      std::sort(g.add.begin(), g.add.end());
      g.add.erase(std::unique(g.add.begin(), g.add.end()), g.add.end());
      std::sort(g.del.begin(), g.del.end());
      g.del.erase(std::unique(g.del.begin(), g.del.end()), g.del.end());
      if (!g.add.empty() || !g.del.empty()) out.push_back(std::move(g));
    }
    return out;
  }

  GroundTask instantiate() {
    GroundTask out;
    out.action_costs = task_.usesActionCosts();
    for (std::size_t p = 0; p < preds_.size(); ++p) {
      if (is_static_[p]) continue;
      const std::size_t arity = preds_[p]->parameters.size();
      for (std::size_t i = 0; i < tuple_count_[p]; ++i) {
        Key key{static_cast<int>(p)};
        std::string name = "(" + preds_[p]->name;
        for (std::size_t j = 0; j < arity; ++j) {
          const int o = tuples_[p][i * arity + j];
          key.push_back(o);
          name += " " + object_names_[o];
        }
        atom_id_[key] = static_cast<AtomId>(out.atoms.size());
        out.atoms.push_back(name + ")");
      }
    }
    for (const auto& fact : task_.problem().init) {
      Key key{pred_id_.at(fact.predicate)};
      for (const auto& arg : fact.args) key.push_back(object_id_.at(arg));
      const auto it = atom_id_.find(key);
      if (it != atom_id_.end()) out.init.push_back(it->second);
    }
    std::sort(out.init.begin(), out.init.end());
    out.init.erase(std::unique(out.init.begin(), out.init.end()), out.init.end());

    for (const Key& key : recorded_) {
      const Schema& s = schemas_[key[0]];
      std::vector<int> b(s.num_slots, -1);
      std::copy(key.begin() + 1, key.end(), b.begin());
      std::vector<Clause> pre{Clause{}};
      if (s.has_pre) pre = dnf(build(s.pre, b, true), s.action->location);
      if (pre.empty()) continue;
      EffectMap effects;
      double cost = 0.0;
      bool cost_defined = true;
      groundEffects(s.eff, b, {Clause{}}, effects, cost, cost_defined);
      if (!cost_defined) continue;
      std::vector<std::string> args;
      for (int p = 0; p < s.num_params; ++p) args.push_back(object_names_[b[p]]);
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

    std::vector<int> none;
    CCond goal;
    int slots = 0;
    goal = compileCondition(task_.problem().goal, {}, slots);
    none.assign(slots, -1);
    const auto goal_dnf = dnf(build(goal, none, true), task_.problem().goal.location);
    if (goal_dnf.empty()) {
      out.goal_impossible = true;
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
    return out;
  }

  const Task& task_;
  std::map<std::string, int> object_id_;
  std::vector<std::string> object_names_;
  std::map<std::string, int> pred_id_;
  std::vector<const Predicate*> preds_;
  std::map<std::string, int> function_id_;
  std::unordered_map<Key, double, KeyHash> function_value_;
  std::vector<bool> is_static_;
  std::map<TypeRef, std::vector<int>> type_domains_;
  std::map<TypeRef, std::vector<char>> type_allowed_;
  std::vector<Schema> schemas_;
  std::unordered_set<Key, KeyHash> reached_;
  std::vector<std::vector<int>> tuples_;
  std::vector<std::size_t> tuple_count_;
  /// [predicate][argument position][object]: indices of the reached tuples with that value.
  std::vector<std::vector<std::vector<std::vector<std::uint32_t>>>> by_arg_;
  std::unordered_set<Key, KeyHash> recorded_set_;
  std::vector<Key> recorded_;
  std::unordered_map<Key, AtomId, KeyHash> atom_id_;
  Key scratch_;
  bool changed_ = false;
};

}  // namespace

GroundTask ground(const Task& task) {
  return Grounder(task).run();
}

bool holds(const GroundCondition& condition, const State& state) {
  for (AtomId a : condition.positive)
    if (!testBit(state, a)) return false;
  for (AtomId a : condition.negative)
    if (testBit(state, a)) return false;
  return true;
}

State initialState(const GroundTask& task) {
  State s(task.words(), 0);
  for (AtomId a : task.init) setBit(s, a);
  return s;
}

State apply(const GroundOperator& op, const State& state) {
  State next = state;
  // Conditions are evaluated in the old state; all deletes happen before all adds.
  for (const auto& e : op.effects)
    if (holds(e.condition, state))
      for (AtomId a : e.del) clearBit(next, a);
  for (const auto& e : op.effects)
    if (holds(e.condition, state))
      for (AtomId a : e.add) setBit(next, a);
  return next;
}

}  // namespace refinery::pddl
