// Sampling-based disabled collision pairs (MoveIt setup assistant's method).
#include "refinery/disabled_pairs.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "refinery/collision_world.h"
#include "refinery/rng.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"

namespace refinery {

namespace {

using PairKey = std::pair<int, int>;

PairKey key(int a, int b) {
  return a < b ? PairKey(a, b) : PairKey(b, a);
}

// Robot link pairs in contact, as link indices.
std::vector<PairKey> collidingLinkPairs(const RobotModel& model, CollisionWorld& world,
                                        const RobotState& state) {
  world.setRobotState(state);
  CollisionReport report;
  world.inCollision(&report);
  std::vector<PairKey> out;
  for (const auto& c : report.contacts) {
    const int a = model.linkIndex(c.body_a);
    const int b = model.linkIndex(c.body_b);
    if (a >= 0 && b >= 0 && a != b) out.push_back(key(a, b));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace

std::vector<SrdfDisabledPair> generateDisabledPairs(const RobotModel& model, CollisionWorld& world,
                                                    std::size_t samples, Rng& rng,
                                                    DisabledPairCounts* counts) {
  const auto& links = model.links();
  const int n = static_cast<int>(links.size());
  std::vector<PairKey> candidates;
  std::vector<PairKey> reenabled;
  for (int a = 0; a < n; ++a) {
    if (links[static_cast<std::size_t>(a)].collision.empty()) continue;
    for (int b = a + 1; b < n; ++b) {
      if (links[static_cast<std::size_t>(b)].collision.empty()) continue;
      candidates.emplace_back(a, b);
      if (!model.linksAdjacent(a, b) && !model.collisionAllowed(a, b)) reenabled.emplace_back(a, b);
    }
  }
  for (const auto& [a, b] : reenabled)
    world.setCollisionAllowed(links[static_cast<std::size_t>(a)].name,
                              links[static_cast<std::size_t>(b)].name, false);

  std::map<PairKey, std::string> reason;
  for (const auto& p : candidates)
    if (model.linksAdjacent(p.first, p.second)) reason[p] = "Adjacent";

  // A non-owning handle: the state lives only inside this call, the caller owns the model.
  RobotState state(std::shared_ptr<const RobotModel>(std::shared_ptr<const RobotModel>(), &model));
  for (const auto& p : collidingLinkPairs(model, world, state))
    if (reason.count(p) == 0) reason[p] = "Default";

  std::map<PairKey, std::size_t> hits;
  const auto& limits = model.variableLimits();
  const Eigen::VectorXd defaults = model.defaultPositions();
  Eigen::VectorXd q = defaults;
  for (std::size_t s = 0; s < samples; ++s) {
    for (int v = 0; v < model.variableCount(); ++v) {
      const VariableLimits& l = limits[static_cast<std::size_t>(v)];
      q[v] = std::isfinite(l.lower) && std::isfinite(l.upper) ? rng.uniform(l.lower, l.upper)
                                                              : defaults[v];
    }
    state.setPositions(q);
    for (const auto& p : collidingLinkPairs(model, world, state)) ++hits[p];
  }
  for (const auto& p : candidates) {
    if (reason.count(p) != 0) continue;
    const auto it = hits.find(p);
    const std::size_t h = it == hits.end() ? 0 : it->second;
    if (h == 0)
      reason[p] = "Never";
    else if (samples > 0 && h == samples)
      reason[p] = "Always";
  }

  for (const auto& [a, b] : reenabled)
    world.setCollisionAllowed(links[static_cast<std::size_t>(a)].name,
                              links[static_cast<std::size_t>(b)].name, true);

  std::vector<SrdfDisabledPair> out;
  DisabledPairCounts tally;
  for (const auto& [p, why] : reason) {
    out.push_back({links[static_cast<std::size_t>(p.first)].name,
                   links[static_cast<std::size_t>(p.second)].name, why});
    if (why == "Adjacent") ++tally.adjacent;
    if (why == "Default") ++tally.in_default;
    if (why == "Always") ++tally.always;
    if (why == "Never") ++tally.never;
  }
  static const std::map<std::string, int> order = {
      {"Adjacent", 0}, {"Default", 1}, {"Always", 2}, {"Never", 3}};
  std::stable_sort(out.begin(), out.end(),
                   [](const SrdfDisabledPair& x, const SrdfDisabledPair& y) {
                     const int ox = order.at(x.reason);
                     const int oy = order.at(y.reason);
                     if (ox != oy) return ox < oy;
                     return std::tie(x.link1, x.link2) < std::tie(y.link1, y.link2);
                   });
  if (counts != nullptr) *counts = tally;
  return out;
}

SrdfDocument srdfWithDisabledPairs(const RobotModel& model,
                                   const std::vector<SrdfDisabledPair>& pairs) {
  SrdfDocument doc = model.srdf();
  if (doc.robot_name.empty()) doc.robot_name = model.name();
  doc.disabled_pairs = pairs;
  return doc;
}

}  // namespace refinery
