#pragma once
/// @file
/// Private to the grounder: ground formulas in negation normal form and their
/// normalisation to clauses (DNF), which is how disjunctive preconditions become several
/// operators and conditional effects get their conditions.

#include <cstddef>
#include <map>
#include <tuple>
#include <vector>

#include "ff_task/grounding.h"
#include "refinery/pddl/ast.h"

namespace refinery::pddl::ff_detail {

/// A ground formula in negation normal form.
struct GF {
  enum class K { True, False, Lit, And, Or };
  K k = K::True;
  AtomId atom = 0;
  bool positive = true;
  std::vector<GF> ch;
};

/// A conjunction of literals, each list sorted.
struct Clause {
  std::vector<AtomId> pos;
  std::vector<AtomId> neg;
  bool operator<(const Clause& o) const { return std::tie(pos, neg) < std::tie(o.pos, o.neg); }
};

/// A DNF with more clauses than this is an error (the task is too complex to compile).
constexpr std::size_t kMaxClauses = 20000;

bool sortedContains(const std::vector<AtomId>& v, AtomId a);

/// Conjunction of two clauses into `out`; false when contradictory.
bool conjoin(const Clause& a, const Clause& b, Clause& out);

/// The constant formula.
GF constant(bool value);
/// The conjunction (`conj`) or disjunction of `parts`, flattened and with constants
/// folded.
GF combine(bool conj, std::vector<GF> parts);

/// `g` as a disjunction of clauses (empty: false). Throws PddlError at `where` when it
/// has more than kMaxClauses.
std::vector<Clause> dnf(const GF& g, const Location& where);

/// An operator's effects by their condition, before the precondition is known.
using EffectMap = std::map<Clause, GroundEffect>;

/// The effects of an operator whose precondition is `pre`: conditions simplified by
/// what the precondition guarantees, contradicted ones dropped, equal ones merged.
std::vector<GroundEffect> specialise(const EffectMap& effects, const Clause& pre);

}  // namespace refinery::pddl::ff_detail
