#include "motion_validation.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>
#include <vector>

namespace refinery::detail {

namespace ob = ompl::base;
namespace og = ompl::geometric;

StepMotionValidator::StepMotionValidator(const ob::SpaceInformationPtr& si, const GroupSpace& space,
                                         double step)
    : ob::MotionValidator(si), space_(space), step_(step) {}

unsigned int StepMotionValidator::segments(const ob::State* a, const ob::State* b,
                                           double step) const {
  const double d = space_.stepDistance(a, b);
  return std::max(1u, static_cast<unsigned int>(std::ceil(d / step - 1e-9)));
}

bool StepMotionValidator::counted(bool ok) const {
  ++(ok ? valid_ : invalid_);
  return ok;
}

bool StepMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  if (!si_->isValid(s2)) return counted(false);
  const unsigned int n = segments(s1, s2, step_);
  bool ok = true;
  if (n >= 2) {
    ob::State* probe = si_->allocState();
    std::queue<std::pair<unsigned int, unsigned int>> ranges;  // interior indices, inclusive
    ranges.emplace(1, n - 1);
    while (ok && !ranges.empty()) {
      const auto [lo, hi] = ranges.front();
      ranges.pop();
      const unsigned int mid = (lo + hi) / 2;
      si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(mid) / n, probe);
      if (!si_->isValid(probe)) ok = false;
      if (lo < mid) ranges.emplace(lo, mid - 1);
      if (mid < hi) ranges.emplace(mid + 1, hi);
    }
    si_->freeState(probe);
  }
  return counted(ok);
}

bool StepMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                      std::pair<ob::State*, double>& lastValid) const {
  const unsigned int n = segments(s1, s2, step_);
  ob::State* probe = si_->allocState();
  bool ok = true;
  for (unsigned int j = 1; j <= n; ++j) {
    si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(j) / n, probe);
    if (!si_->isValid(probe)) {
      const double fraction = static_cast<double>(j - 1) / n;
      lastValid.second = fraction;
      if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, fraction, lastValid.first);
      ok = false;
      break;
    }
  }
  si_->freeState(probe);
  return counted(ok);
}

// The re-validation after simplification and interpolation: it catches whatever those did
// not check (or checked only at the search's coarser step). It cannot see between the
// states it checks: give the collision world some padding for a margin.
long firstInvalidSegment(const ob::SpaceInformationPtr& si, const StepMotionValidator& validator,
                         const og::PathGeometric& path, double step) {
  const auto& space = si->getStateSpace();
  ob::State* probe = si->allocState();
  // Within bounds up to rounding (SO2 interpolation can land a hair past pi, which OMPL's
  // satisfiesBounds refuses although the angle is fine). Compared value by value, not by
  // the space's distance: SO2StateSpace::distance asserts that both states are in bounds,
  // and OMPL's Debian build keeps its assertions.
  std::vector<double> given;
  std::vector<double> bounded;
  const auto in_bounds = [&](const ob::State* state) {
    si->copyState(probe, state);
    space->enforceBounds(probe);
    space->copyToReals(given, state);
    space->copyToReals(bounded, probe);
    for (std::size_t k = 0; k < given.size(); ++k) {
      const double moved = std::abs(given[k] - bounded[k]);
      // An angle a hair past pi comes back a whole turn away.
      if (moved > 1e-9 && std::abs(moved - 2.0 * M_PI) > 1e-9) return false;
    }
    return true;
  };
  long bad = -1;
  const std::size_t count = path.getStateCount();
  for (std::size_t k = 0; bad < 0 && k < count; ++k) {
    if (!in_bounds(path.getState(k))) bad = static_cast<long>(k == 0 ? 0 : k - 1);
  }
  if (bad < 0 && count > 0 && !si->isValid(path.getState(0))) bad = 0;
  for (std::size_t k = 0; bad < 0 && k + 1 < count; ++k) {
    const ob::State* a = path.getState(k);
    const ob::State* b = path.getState(k + 1);
    const unsigned int steps = validator.segments(a, b, step);
    for (unsigned int j = 1; j <= steps; ++j) {
      space->interpolate(a, b, static_cast<double>(j) / static_cast<double>(steps), probe);
      space->enforceBounds(probe);
      if (!si->isValid(probe)) {
        bad = static_cast<long>(k);
        break;
      }
    }
  }
  si->freeState(probe);
  return bad;
}

void densifyPath(const StepMotionValidator& validator, og::PathGeometric& path, double step,
                 int max_waypoints) {
  const auto si = path.getSpaceInformation();
  std::size_t count = 1;
  for (std::size_t k = 0; k + 1 < path.getStateCount(); ++k)
    count += validator.segments(path.getState(k), path.getState(k + 1), step);
  if (count > static_cast<std::size_t>(max_waypoints)) {
    path.interpolate(static_cast<unsigned int>(max_waypoints));
    return;
  }
  og::PathGeometric dense(si);
  ob::State* probe = si->allocState();
  for (std::size_t k = 0; k < path.getStateCount(); ++k) {
    dense.append(path.getState(k));
    if (k + 1 == path.getStateCount()) break;
    const ob::State* a = path.getState(k);
    const ob::State* b = path.getState(k + 1);
    const unsigned int steps = validator.segments(a, b, step);
    for (unsigned int j = 1; j < steps; ++j) {
      si->getStateSpace()->interpolate(a, b, static_cast<double>(j) / steps, probe);
      dense.append(probe);
    }
  }
  si->freeState(probe);
  path = dense;
}

}  // namespace refinery::detail
