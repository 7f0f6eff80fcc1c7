// Time-optimal rest-at-corners timing of piecewise-linear paths (see the header for why).
#include "refinery/time_parameterization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace refinery {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
/// Shorter segments are treated as not moving (they have no direction).
constexpr double kZeroLength = 1e-12;

/// The least speed and acceleration limits of the path parameter over one segment whose
/// unit direction is `direction`, folded into `speed` and `accel`.
void foldLimits(const Eigen::VectorXd& direction, const MotionLimits& limits, double& speed,
                double& accel) {
  for (Eigen::Index j = 0; j < direction.size(); ++j) {
    const double share = std::abs(direction[j]);
    if (share <= 0.0) continue;
    const auto k = static_cast<std::size_t>(j);
    speed = std::min(speed, limits.max_velocity[k] / share);
    accel = std::min(accel, limits.max_acceleration[k] / share);
  }
}

}  // namespace

void MotionLimits::check() const {
  const std::size_t n = max_velocity.size();
  if (max_acceleration.size() != n || wraps.size() != n || (!names.empty() && names.size() != n))
    throw std::invalid_argument("MotionLimits: the limit vectors differ in size");
  for (std::size_t j = 0; j < n; ++j) {
    if (!(max_velocity[j] > 0.0))
      throw std::invalid_argument("MotionLimits: velocity limit of variable " + std::to_string(j) +
                                  " is not > 0");
    if (!(max_acceleration[j] > 0.0) || !std::isfinite(max_acceleration[j]))
      throw std::invalid_argument("MotionLimits: acceleration limit of variable " +
                                  std::to_string(j) + " is not a finite number > 0");
  }
}

Eigen::VectorXd pathDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                               const std::vector<bool>& wraps) {
  Eigen::VectorXd d = b - a;
  for (Eigen::Index j = 0; j < d.size(); ++j) {
    if (!wraps[static_cast<std::size_t>(j)]) continue;
    // As SO2StateSpace::interpolate: the direct way when it is at most half a turn.
    if (d[j] > kPi) d[j] -= 2.0 * kPi;
    if (d[j] < -kPi) d[j] += 2.0 * kPi;
  }
  return d;
}

double restToRestTime(double length, double velocity, double acceleration) {
  if (length <= 0.0) return 0.0;
  if (std::isinf(velocity) || length < velocity * velocity / acceleration)
    return 2.0 * std::sqrt(length / acceleration);
  return length / velocity + velocity / acceleration;
}

TimedPath::TimedPath(std::vector<Eigen::VectorXd> waypoints, MotionLimits limits)
    : waypoints_(std::move(waypoints)), limits_(std::move(limits)) {
  limits_.check();
  for (const auto& w : waypoints_) {
    if (static_cast<std::size_t>(w.size()) != limits_.size())
      throw std::invalid_argument("TimedPath: a waypoint has " + std::to_string(w.size()) +
                                  " values for " + std::to_string(limits_.size()) + " limits");
  }
  if (waypoints_.empty()) return;
  const std::size_t segments = waypoints_.size() - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    deltas_.push_back(pathDifference(waypoints_[i], waypoints_[i + 1], limits_.wraps));
    lengths_.push_back(deltas_.back().norm());
  }

  // Straight runs: a segment that turns away from the run's last direction starts a new
  // one; segments that do not move join the run they are in.
  Eigen::VectorXd direction;
  for (std::size_t i = 0; i < segments; ++i) {
    const bool moves = lengths_[i] > kZeroLength;
    const Eigen::VectorXd unit = moves ? Eigen::VectorXd(deltas_[i] / lengths_[i]) : direction;
    const bool turns =
        moves && direction.size() > 0 && (unit - direction).norm() > kCollinearTolerance;
    if (runs_.empty() || turns) {
      runs_.push_back(Run{i, i});
      direction.resize(0);
    }
    runs_.back().last = i + 1;
    if (moves) direction = unit;
  }

  times_.assign(waypoints_.size(), 0.0);
  arc_.assign(segments, 0.0);
  double clock = 0.0;
  for (Run& run : runs_) {
    double speed = kInf;
    double accel = kInf;
    for (std::size_t i = run.first; i < run.last; ++i) {
      arc_[i] = run.length;
      run.length += lengths_[i];
      if (lengths_[i] > kZeroLength) foldLimits(deltas_[i] / lengths_[i], limits_, speed, accel);
    }
    run.start_time = clock;
    if (run.length > kZeroLength) {
      run.acceleration = accel;
      run.duration = restToRestTime(run.length, speed, accel);
      // A triangle peaks at sqrt(L·a); a trapezoid cruises at the speed limit.
      run.peak_speed = std::min(speed, std::sqrt(run.length * accel));
    }
    for (std::size_t i = run.first; i < run.last; ++i)
      times_[i + 1] = clock + timeAt(run, arc_[i] + lengths_[i]);
    clock += run.duration;
    times_[run.last] = clock;  // exactly, whatever rounding timeAt had
  }
}

double TimedPath::timeAt(const Run& run, double s) const {
  if (run.duration <= 0.0) return 0.0;
  const double a = run.acceleration;
  const double v = run.peak_speed;
  const double ramp = v * v / (2.0 * a);  // s covered while speeding up (and slowing down)
  if (s <= ramp) return std::sqrt(2.0 * std::max(0.0, s) / a);
  if (s <= run.length - ramp) return v / a + (s - ramp) / v;
  return run.duration - std::sqrt(2.0 * std::max(0.0, run.length - s) / a);
}

void TimedPath::profileAt(const Run& run, double t, double& s, double& speed, double& accel) const {
  s = speed = accel = 0.0;
  if (run.duration <= 0.0) return;
  const double a = run.acceleration;
  const double v = run.peak_speed;
  const double ramp_time = v / a;
  t = std::clamp(t, 0.0, run.duration);
  if (t < ramp_time) {
    s = 0.5 * a * t * t;
    speed = a * t;
    accel = a;
  } else if (t <= run.duration - ramp_time) {
    s = 0.5 * v * ramp_time + v * (t - ramp_time);
    speed = v;
  } else {
    const double left = run.duration - t;
    s = run.length - 0.5 * a * left * left;
    speed = a * left;
    accel = -a;
  }
}

PathSample TimedPath::sample(double t) const {
  PathSample out;
  if (waypoints_.empty()) return out;
  const auto n = static_cast<Eigen::Index>(limits_.size());
  out.velocity = Eigen::VectorXd::Zero(n);
  out.acceleration = Eigen::VectorXd::Zero(n);
  out.position = waypoints_.front();
  if (!runs_.empty()) {
    t = std::clamp(t, 0.0, duration());
    // The last run that has started by t.
    const auto later =
        std::upper_bound(runs_.begin(), runs_.end(), t,
                         [](double time, const Run& r) { return time < r.start_time; });
    const Run& run = *std::prev(later);
    double s = 0.0;
    double speed = 0.0;
    double accel = 0.0;
    profileAt(run, t - run.start_time, s, speed, accel);
    // The segment of the run that s lies on (the last one that starts at or before s and
    // moves).
    std::size_t seg = run.first;
    for (std::size_t i = run.first; i < run.last; ++i) {
      if (arc_[i] <= s && lengths_[i] > kZeroLength) seg = i;
    }
    if (lengths_[seg] > kZeroLength) {
      const double along = std::clamp((s - arc_[seg]) / lengths_[seg], 0.0, 1.0);
      const Eigen::VectorXd unit = deltas_[seg] / lengths_[seg];
      out.position = waypoints_[seg] + deltas_[seg] * along;
      out.velocity = unit * speed;
      out.acceleration = unit * accel;
    } else {
      out.position = waypoints_[seg];
    }
  }
  return out;
}

}  // namespace refinery
