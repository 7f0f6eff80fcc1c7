// Phase 1 of the grounding: relaxed reachability (see reachability.h).
#include "ff_task/reachability.h"

namespace refinery::pddl::ff_detail {

namespace {
std::vector<std::size_t> aritiesOf(const LiftedTask& lifted) {
  std::vector<std::size_t> arities;
  for (const Predicate* p : lifted.preds) arities.push_back(p->parameters.size());
  return arities;
}
}  // namespace

Reachability::Reachability(const LiftedTask& lifted)
    : lifted_(lifted), reached_(lifted.object_names.size(), aritiesOf(lifted)) {
  const std::size_t num_preds = lifted.preds.size();
  tuples_.assign(num_preds, {});
  tuple_count_.assign(num_preds, 0);
  by_arg_.resize(num_preds);
  for (std::size_t p = 0; p < num_preds; ++p)
    by_arg_[p].assign(lifted.preds[p]->parameters.size(),
                      std::vector<std::vector<std::uint32_t>>(lifted.object_names.size()));
  for (const Key& key : lifted.init_facts) addReached(key);
}

void Reachability::run() {
  do {
    changed_ = false;
    for (std::size_t i = 0; i < lifted_.schemas.size(); ++i) {
      std::vector<int> b(lifted_.schemas[i].num_slots, -1);
      join(i, b, 0);
    }
  } while (changed_);
}

bool Reachability::addReached(const Key& key) {
  if (!reached_.insert(key[0], key.data() + 1)) return false;
  auto& flat = tuples_[key[0]];
  flat.insert(flat.end(), key.begin() + 1, key.end());
  const auto index = static_cast<std::uint32_t>(tuple_count_[key[0]]++);
  auto& by_arg = by_arg_[key[0]];
  for (std::size_t j = 0; j + 1 < key.size(); ++j) by_arg[j][key[j + 1]].push_back(index);
  return true;
}

bool Reachability::isReached(int pred, const std::vector<int>& terms,
                             const std::vector<int>& binding) {
  scratch_.resize(terms.size());
  for (std::size_t i = 0; i < terms.size(); ++i)
    scratch_[i] = terms[i] >= 0 ? terms[i] : binding[-terms[i] - 1];
  return reached_.contains(pred, scratch_.data());
}

bool Reachability::relaxedHolds(const CCond& c, std::vector<int>& b, bool positive) {
  switch (c.kind) {
    case Condition::Kind::Atom:
      if (positive) return isReached(c.pred, c.terms, b);
      return lifted_.is_static[c.pred] ? !isReached(c.pred, c.terms, b) : true;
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

void Reachability::relaxedEffects(const CEff& e, std::vector<int>& b) {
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

void Reachability::onBinding(std::size_t schema_index, std::vector<int>& b) {
  const Schema& s = lifted_.schemas[schema_index];
  for (int p = 0; p < s.num_params; ++p)
    if (!(*s.param_allowed[p])[b[p]]) return;
  if (s.has_pre && !relaxedHolds(s.pre, b, true)) return;
  Key key{static_cast<int>(schema_index)};
  key.insert(key.end(), b.begin(), b.begin() + s.num_params);
  const bool fresh = recorded_set_.insert(key).second;
  if (fresh) recorded_.push_back(key);
  if (fresh || s.conditional_adds) relaxedEffects(s.eff, b);
}

void Reachability::enumerateFree(std::size_t schema_index, std::vector<int>& b, int p) {
  const Schema& s = lifted_.schemas[schema_index];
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

void Reachability::join(std::size_t schema_index, std::vector<int>& b, std::size_t k) {
  const Schema& s = lifted_.schemas[schema_index];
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

}  // namespace refinery::pddl::ff_detail
