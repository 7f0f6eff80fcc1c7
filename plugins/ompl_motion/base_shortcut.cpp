#include "base_shortcut.h"

#include <array>
#include <cmath>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "angles.h"

namespace refinery::detail {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTurnWeight = 0.1;  // metres per radian turned, in a path's cost

const ob::SE2StateSpace::StateType& se2(const ob::State* s) {
  return *s->as<ob::SE2StateSpace::StateType>();
}

double xyDistance(const ob::State* a, const ob::State* b) {
  return std::hypot(se2(b).getX() - se2(a).getX(), se2(b).getY() - se2(a).getY());
}
double turn(const ob::State* a, const ob::State* b) {
  return std::abs(wrapAngle(se2(b).getYaw() - se2(a).getYaw()));
}
double stepCost(const ob::State* a, const ob::State* b) {
  return xyDistance(a, b) + kTurnWeight * turn(a, b);
}

// Cost of the stretch of `states` from index `from` to index `to` (inclusive).
double stretchCost(const std::vector<const ob::State*>& states, std::size_t from, std::size_t to) {
  double cost = 0.0;
  for (std::size_t k = from; k < to; ++k) cost += stepCost(states[k], states[k + 1]);
  return cost;
}

// A path through a, the poses (x, y, yaw) given, and b; valid when every motion is free.
std::optional<og::PathGeometric> through(const ob::SpaceInformationPtr& si, const ob::State* a,
                                         const ob::State* b,
                                         const std::vector<std::array<double, 3>>& poses) {
  og::PathGeometric path(si, a);
  ob::State* via = si->allocState();
  for (const auto& p : poses) {
    via->as<ob::SE2StateSpace::StateType>()->setXY(p[0], p[1]);
    via->as<ob::SE2StateSpace::StateType>()->setYaw(wrapAngle(p[2]));
    path.append(via);
  }
  si->freeState(via);
  path.append(b);
  for (std::size_t k = 0; k + 1 < path.getStateCount(); ++k) {
    if (!si->checkMotion(path.getState(k), path.getState(k + 1))) return std::nullopt;
  }
  return path;
}

}  // namespace

double baseTranslation(const og::PathGeometric& path) {
  double d = 0.0;
  for (std::size_t k = 0; k + 1 < path.getStateCount(); ++k)
    d += xyDistance(path.getState(k), path.getState(k + 1));
  return d;
}

double baseRotation(const og::PathGeometric& path) {
  double d = 0.0;
  for (std::size_t k = 0; k + 1 < path.getStateCount(); ++k)
    d += turn(path.getState(k), path.getState(k + 1));
  return d;
}

std::optional<og::PathGeometric> connectBase(const ob::SpaceInformationPtr& si, const ob::State* a,
                                             const ob::State* b, double max_cost) {
  const double ax = se2(a).getX(), ay = se2(a).getY(), ayaw = se2(a).getYaw();
  const double bx = se2(b).getX(), by = se2(b).getY(), byaw = se2(b).getYaw();
  const bool turns = std::abs(wrapAngle(byaw - ayaw)) > 1e-9;
  const bool drives = std::hypot(bx - ax, by - ay) > 1e-9;
  // The first three cost the same: they drive the same line and turn the same angle.
  if (stepCost(a, b) >= max_cost) return std::nullopt;
  if (auto straight = through(si, a, b, {})) return straight;
  if (!turns || !drives) return std::nullopt;                  // nothing else to try
  if (auto p = through(si, a, b, {{bx, by, ayaw}})) return p;  // drive, then turn
  if (auto p = through(si, a, b, {{ax, ay, byaw}})) return p;  // turn, then drive
  // Face the drive, forwards or backwards: a turn the short way to either heading.
  const double forward = std::atan2(by - ay, bx - ax);
  const double heading =
      std::abs(wrapAngle(forward - ayaw)) <= kPi / 2 ? forward : wrapAngle(forward + kPi);
  const double cost =
      std::hypot(bx - ax, by - ay) +
      kTurnWeight * (std::abs(wrapAngle(heading - ayaw)) + std::abs(wrapAngle(byaw - heading)));
  if (cost >= max_cost) return std::nullopt;
  return through(si, a, b, {{ax, ay, heading}, {bx, by, heading}});
}

void shortcutBase(const ob::SpaceInformationPtr& si, og::PathGeometric& path, ompl::RNG& rng,
                  int attempts, const ob::PlannerTerminationCondition& ptc) {
  if (path.getStateCount() < 2) return;
  // SO2StateSpace::distance asserts that both states are in bounds (OMPL's Debian build
  // keeps its assertions) and the planner's heading can lie a hair past pi; the states the
  // shortcuts splice in are wrapped already, so once here is enough.
  for (ob::State* state : path.getStates()) si->enforceBounds(state);
  // Replaces the states strictly between `from` and `to` with the interior of `link`.
  const auto splice = [&](std::size_t from, std::size_t to, const og::PathGeometric& link) {
    og::PathGeometric out(si);
    for (std::size_t k = 0; k <= from; ++k) out.append(path.getState(k));
    for (std::size_t k = 1; k + 1 < link.getStateCount(); ++k) out.append(link.getState(k));
    for (std::size_t k = to; k < path.getStateCount(); ++k) out.append(path.getState(k));
    path = out;
  };
  const auto states = [&] {
    std::vector<const ob::State*> out;
    for (std::size_t k = 0; k < path.getStateCount(); ++k) out.push_back(path.getState(k));
    return out;
  };
  constexpr double kGain = 1e-6;

  // Between the ends, then from each waypoint past the next one (what OMPL's vertex
  // reduction tries with straight motions only). Not every pair: that costs more checks
  // than the random shortcuts below, which find the same.
  if (path.getStateCount() > 2) {
    const auto s = states();
    if (const auto link =
            connectBase(si, s.front(), s.back(), stretchCost(s, 0, s.size() - 1) - kGain))
      splice(0, s.size() - 1, *link);
  }
  for (std::size_t i = 0; i + 2 < path.getStateCount() && !ptc; ++i) {
    const auto s = states();
    if (const auto link = connectBase(si, s[i], s[i + 2], stretchCost(s, i, i + 2) - kGain))
      splice(i, i + 2, *link);
  }

  // Between two random points on different segments, measured along the path's length.
  ob::State* p1 = si->allocState();
  ob::State* p2 = si->allocState();
  // Stop early after this many attempts in a row that shortened nothing: the path is most
  // likely as short as these connections make it.
  constexpr int kMaxMisses = 10;
  int misses = 0;
  for (int attempt = 0; attempt < attempts && !ptc && path.getStateCount() >= 2; ++attempt) {
    const auto s = states();
    std::vector<double> at(s.size(), 0.0);  // length along the path at each waypoint
    for (std::size_t k = 1; k < s.size(); ++k) at[k] = at[k - 1] + si->distance(s[k - 1], s[k]);
    if (!(at.back() > 0.0)) break;
    double t1 = rng.uniformReal(0.0, at.back()), t2 = rng.uniformReal(0.0, at.back());
    if (t1 > t2) std::swap(t1, t2);
    const auto segment = [&](double t) {
      std::size_t k = 0;
      while (k + 2 < s.size() && at[k + 1] <= t) ++k;
      return k;
    };
    const std::size_t k1 = segment(t1), k2 = segment(t2);
    if (k1 == k2) continue;  // one straight segment: nothing to gain
    const auto point = [&](std::size_t k, double t, ob::State* out) {
      const double len = at[k + 1] - at[k];
      si->getStateSpace()->interpolate(s[k], s[k + 1], len > 0.0 ? (t - at[k]) / len : 0.0, out);
    };
    point(k1, t1, p1);
    point(k2, t2, p2);
    const double old_cost =
        stepCost(p1, s[k1 + 1]) + stretchCost(s, k1 + 1, k2) + stepCost(s[k2], p2);
    const auto link = connectBase(si, p1, p2, old_cost - kGain);
    if (!link) {
      if (++misses >= kMaxMisses) break;
      continue;
    }
    misses = 0;
    // The stretch's ends must be joined to the kept parts by valid motions: they lie on
    // checked segments of the path, so p1 and p2 are kept as waypoints.
    og::PathGeometric out(si);
    for (std::size_t k = 0; k <= k1; ++k) out.append(s[k]);
    out.append(p1);
    for (std::size_t k = 1; k + 1 < link->getStateCount(); ++k) out.append(link->getState(k));
    out.append(p2);
    for (std::size_t k = k2 + 1; k < s.size(); ++k) out.append(s[k]);
    path = out;
  }
  si->freeState(p1);
  si->freeState(p2);
}

}  // namespace refinery::detail
