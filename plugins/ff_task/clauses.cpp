// Ground formulas to clauses (see clauses.h).
#include "ff_task/clauses.h"

#include <algorithm>
#include <iterator>
#include <string>

#include "refinery/error.h"

namespace refinery::pddl::ff_detail {

namespace {

[[noreturn]] void tooBig(const Location& where) {
  throw PddlError(where.str() + ": the condition has more than " + std::to_string(kMaxClauses) +
                  " disjuncts after grounding (too complex to compile)");
}

}  // namespace

bool sortedContains(const std::vector<AtomId>& v, AtomId a) {
  return std::binary_search(v.begin(), v.end(), a);
}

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

GF constant(bool value) {
  GF g;
  g.k = value ? GF::K::True : GF::K::False;
  return g;
}

GF combine(bool conj, std::vector<GF> parts) {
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

std::vector<GroundEffect> specialise(const EffectMap& effects, const Clause& pre) {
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

}  // namespace refinery::pddl::ff_detail
