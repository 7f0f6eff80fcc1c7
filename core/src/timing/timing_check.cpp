// checkTiming: an independent check of a timed piecewise-linear path against its limits.
// It shares nothing with TimedPath but pathDifference and restToRestTime (whose formulas
// the tests pin down), so that a mistake in TimedPath's runs or profiles shows here.
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "refinery/time_parameterization.h"

namespace refinery {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRelative = 1e-6;  ///< slack for rounding, relative to the limit
constexpr double kAbsoluteTime = 1e-9;
constexpr double kZeroLength = 1e-12;
/// Looser than TimedPath::kCollinearTolerance: for the checks that hold on any path the
/// checker may see fewer stops than TimedPath made (its conditions then only get weaker),
/// never more.
constexpr double kRunTolerance = 1e-4;

/// The least time to cover `length` starting (or ending) at rest: sqrt(2L/a) while the
/// speed limit is not reached, L/v + v/(2a) once it is.
double fromRestTime(double length, double velocity, double acceleration) {
  if (length <= 0.0) return 0.0;
  if (std::isinf(velocity) || length <= velocity * velocity / (2.0 * acceleration))
    return std::sqrt(2.0 * length / acceleration);
  return length / velocity + velocity / (2.0 * acceleration);
}

std::string nameOf(const MotionLimits& limits, int j) {
  const auto k = static_cast<std::size_t>(j);
  return k < limits.names.size() ? limits.names[k] : "variable " + std::to_string(j);
}

bool tooShort(double took, double least) {
  return took < least * (1.0 - kRelative) - kAbsoluteTime;
}

/// Calls `check(first, last)` on every straight run of segments [first, last): a segment
/// that turns away from the last moving one's direction by more than `tolerance` starts
/// the next. Stops at, and returns, the first violation.
template <class Check>
std::optional<TimingViolation> forEachRun(const std::vector<Eigen::VectorXd>& deltas,
                                          double tolerance, const Check& check) {
  std::size_t first = 0;
  Eigen::VectorXd direction;
  for (std::size_t i = 0; i < deltas.size(); ++i) {
    const double len = deltas[i].norm();
    if (len <= kZeroLength) continue;
    const Eigen::VectorXd unit = deltas[i] / len;
    if (direction.size() > 0 && (unit - direction).norm() > tolerance) {
      if (auto v = check(first, i)) return v;
      first = i;
    }
    direction = unit;
  }
  if (deltas.empty()) return std::nullopt;
  return check(first, deltas.size());
}

/// Between two rests each variable on its own must cover the total variation of its
/// values (a rest-to-rest motion of |q_j| along its own arc length), the stretches from
/// the first rest from rest and those to the last rest to rest. This holds for any path,
/// so the runs may be found loosely.
std::optional<TimingViolation> checkEachVariable(const std::vector<Eigen::VectorXd>& deltas,
                                                 const std::vector<double>& times,
                                                 std::size_t first, std::size_t last,
                                                 const MotionLimits& limits) {
  for (std::size_t k = 0; k < limits.size(); ++k) {
    const double v = limits.max_velocity[k];
    const double a = limits.max_acceleration[k];
    const auto j = static_cast<Eigen::Index>(k);
    const int var = static_cast<int>(k);
    double from_start = 0.0;
    for (std::size_t i = first; i < last; ++i) {
      from_start += std::abs(deltas[i][j]);
      const bool whole = i + 1 == last;
      const double least =
          whole ? restToRestTime(from_start, v, a) : fromRestTime(from_start, v, a);
      const double took = times[i + 1] - times[first];
      if (from_start > kZeroLength && tooShort(took, least))
        return TimingViolation{i, var,
                               fmt::format("{}: moves {:.6g} over segments {}-{} ({}) in {:.6g} "
                                           "s, its limits need at least {:.6g} s",
                                           nameOf(limits, var), from_start, first, i,
                                           whole ? "rest to rest" : "from rest", took, least)};
    }
    double to_end = 0.0;
    for (std::size_t i = last; i-- > first + 1;) {
      to_end += std::abs(deltas[i][j]);
      const double least = fromRestTime(to_end, v, a);
      const double took = times[last] - times[i];
      if (to_end > kZeroLength && tooShort(took, least))
        return TimingViolation{i, var,
                               fmt::format("{}: moves {:.6g} over segments {}-{} (to rest) in "
                                           "{:.6g} s, its limits need at least {:.6g} s",
                                           nameOf(limits, var), to_end, i, last - 1, took, least)};
    }
  }
  return std::nullopt;
}

/// On one straight run the variables move together along its direction d, so the run's
/// length L takes at least restToRestTime(L, min_j v_j/|d_j|, min_j a_j/|d_j|): tighter
/// than each variable alone when one variable's velocity and another's acceleration bind.
/// Valid only between stops the timing really makes, so the runs are found by the rule
/// TimedPath stops by.
std::optional<TimingViolation> checkStraightRun(const std::vector<Eigen::VectorXd>& deltas,
                                                const std::vector<double>& times, std::size_t first,
                                                std::size_t last, const MotionLimits& limits) {
  double length = 0.0;
  double speed = kInf;
  double accel = kInf;
  int binding = 0;
  for (std::size_t i = first; i < last; ++i) {
    const double len = deltas[i].norm();
    length += len;
    if (len <= kZeroLength) continue;
    for (std::size_t k = 0; k < limits.size(); ++k) {
      const double share = std::abs(deltas[i][static_cast<Eigen::Index>(k)]) / len;
      if (share <= 0.0) continue;
      speed = std::min(speed, limits.max_velocity[k] / share);
      if (limits.max_acceleration[k] / share < accel) {
        accel = limits.max_acceleration[k] / share;
        binding = static_cast<int>(k);
      }
    }
  }
  const double least = restToRestTime(length, speed, accel);
  const double took = times[last] - times[first];
  if (length > kZeroLength && tooShort(took, least))
    return TimingViolation{
        last - 1, binding,
        fmt::format("{}: the straight run of segments {}-{} ({:.6g} along "
                    "the path) takes {:.6g} s, the limits need at least "
                    "{:.6g} s",
                    nameOf(limits, binding), first, last - 1, length, took, least)};
  return std::nullopt;
}

}  // namespace

std::optional<TimingViolation> checkTiming(const std::vector<Eigen::VectorXd>& waypoints,
                                           const std::vector<double>& times,
                                           const MotionLimits& limits) {
  limits.check();
  if (times.size() != waypoints.size())
    return TimingViolation{
        0, -1, fmt::format("{} times for {} waypoints", times.size(), waypoints.size())};
  if (waypoints.empty()) return std::nullopt;
  for (const auto& w : waypoints) {
    if (static_cast<std::size_t>(w.size()) != limits.size())
      return TimingViolation{
          0, -1, fmt::format("a waypoint has {} values for {} limits", w.size(), limits.size())};
  }
  if (!(std::abs(times.front()) <= kAbsoluteTime))
    return TimingViolation{0, -1, fmt::format("the times start at {}, not 0", times.front())};

  std::vector<Eigen::VectorXd> deltas;
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const double dt = times[i + 1] - times[i];
    if (!std::isfinite(times[i + 1]) || dt < 0.0)
      return TimingViolation{i, -1, fmt::format("time {} follows {}", times[i + 1], times[i])};
    deltas.push_back(pathDifference(waypoints[i], waypoints[i + 1], limits.wraps));
    const Eigen::VectorXd& d = deltas.back();
    for (Eigen::Index j = 0; j < d.size(); ++j) {
      const double moved = std::abs(d[j]);
      if (moved <= kZeroLength) continue;
      const int v = static_cast<int>(j);
      if (dt <= 0.0)
        return TimingViolation{
            i, v, fmt::format("{}: moves {:.6g} in no time", nameOf(limits, v), moved)};
      const double mean = moved / dt;
      const double limit = limits.max_velocity[static_cast<std::size_t>(j)];
      if (mean > limit * (1.0 + kRelative))
        return TimingViolation{i, v,
                               fmt::format("{}: mean velocity {:.6g} exceeds the limit {:.6g}",
                                           nameOf(limits, v), mean, limit)};
    }
  }

  // Runs found afresh: loosely for what holds on any path, by TimedPath's rule for what
  // holds on a straight line only.
  if (auto v = forEachRun(deltas, kRunTolerance, [&](std::size_t first, std::size_t last) {
        return checkEachVariable(deltas, times, first, last, limits);
      }))
    return v;
  if (auto v = forEachRun(deltas, TimedPath::kCollinearTolerance,
                          [&](std::size_t first, std::size_t last) {
                            return checkStraightRun(deltas, times, first, last, limits);
                          }))
    return v;
  return std::nullopt;
}

}  // namespace refinery
