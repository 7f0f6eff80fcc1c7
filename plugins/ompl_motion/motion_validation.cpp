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
                                         double step, FirstInvalidState first_invalid)
    : ob::MotionValidator(si),
      space_(space),
      step_(step),
      first_invalid_(std::move(first_invalid)),
      probe_(si->allocState()) {}

StepMotionValidator::~StepMotionValidator() {
  si_->freeState(probe_);
}

unsigned int StepMotionValidator::segments(const ob::State* a, const ob::State* b,
                                           double step) const {
  const double d = space_.stepDistance(a, b);
  return std::max(1u, static_cast<unsigned int>(std::ceil(d / step - 1e-9)));
}

bool StepMotionValidator::counted(bool ok) const {
  ++(ok ? valid_ : invalid_);
  return ok;
}

long StepMotionValidator::firstInvalid(const ob::State* a, const ob::State* b,
                                       const Probes& probes) const {
  const auto& space = si_->getStateSpace();
  const std::size_t count = probes.fractions.size() + (probes.end_first ? 1 : 0);
  columns_.resize(static_cast<Eigen::Index>(space_.dimension()), static_cast<Eigen::Index>(count));
  Eigen::Index column = 0;
  if (probes.end_first) {
    space_.fromState(b, values_);
    columns_.col(column++) = values_;
  }
  for (const double fraction : probes.fractions) {
    space->interpolate(a, b, fraction, probe_);
    if (probes.enforce_bounds) space->enforceBounds(probe_);
    space_.fromState(probe_, values_);
    columns_.col(column++) = values_;
  }
  return first_invalid_(columns_);
}

bool StepMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  const unsigned int n = segments(s1, s2, step_);
  // s2, then the interior (indices 1 .. n-1 of n) in breadth-first bisection order.
  probes_.end_first = true;
  probes_.enforce_bounds = false;
  probes_.fractions.clear();
  std::queue<std::pair<unsigned int, unsigned int>> ranges;  // inclusive
  if (n >= 2) ranges.emplace(1, n - 1);
  while (!ranges.empty()) {
    const auto [lo, hi] = ranges.front();
    ranges.pop();
    const unsigned int mid = (lo + hi) / 2;
    probes_.fractions.push_back(static_cast<double>(mid) / n);
    if (lo < mid) ranges.emplace(lo, mid - 1);
    if (mid < hi) ranges.emplace(mid + 1, hi);
  }
  return counted(firstInvalid(s1, s2, probes_) < 0);
}

bool StepMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                      std::pair<ob::State*, double>& lastValid) const {
  const unsigned int n = segments(s1, s2, step_);
  probes_.end_first = false;
  probes_.enforce_bounds = false;
  probes_.fractions.clear();
  for (unsigned int j = 1; j <= n; ++j) probes_.fractions.push_back(static_cast<double>(j) / n);
  const long bad = firstInvalid(s1, s2, probes_);
  if (bad >= 0) {
    const double fraction = static_cast<double>(bad) / n;
    lastValid.second = fraction;
    if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, fraction, lastValid.first);
  }
  return counted(bad < 0);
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
  si->freeState(probe);
  StepMotionValidator::Probes probes;
  probes.enforce_bounds = true;
  for (std::size_t k = 0; bad < 0 && k + 1 < count; ++k) {
    const ob::State* a = path.getState(k);
    const ob::State* b = path.getState(k + 1);
    const unsigned int steps = validator.segments(a, b, step);
    probes.fractions.clear();
    for (unsigned int j = 1; j <= steps; ++j)
      probes.fractions.push_back(static_cast<double>(j) / static_cast<double>(steps));
    if (validator.firstInvalid(a, b, probes) >= 0) bad = static_cast<long>(k);
  }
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
