#pragma once
/// @file
/// Time stamps for piecewise-linear joint-space paths under per-variable velocity and
/// acceleration limits, a sampler of the timed motion, and an independent checker.
///
/// The paths Refinery plans are waypoint lists whose straight segments are what the
/// collision checker validated, so the timed motion must follow those segments exactly.
/// With finite accelerations a piecewise-linear path can only be followed exactly if the
/// robot comes to rest wherever the direction changes (a corner would otherwise need an
/// instant change of velocity). The time-optimal motion is therefore rest-to-rest on each
/// straight run, and on a run the joints move together as q(t) = q0 + d·s(t) (d the unit
/// direction), which turns every joint's limits into limits of the path parameter s:
/// ṡ <= min_j v_j/|d_j| and |s̈| <= min_j a_j/|d_j|. The fastest such s(t) is a trapezoidal
/// (or, on short runs, triangular) speed profile. Consecutive segments whose directions
/// agree (densely interpolated straight lines) are merged into one run, so the robot does not
/// stop at every waypoint.
///
/// Angular variables that wrap (continuous joints, a planar joint's theta) move along the
/// shortest angular difference in [-pi, pi], as the OMPL plugin's SO(2) spaces interpolate.
/// (That plugin hands back such joints unwrapped, each step the short way, so for its paths
/// this is the plain difference.)

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace refinery {

/// The limits of a path's variables, aligned with the waypoints' coordinates.
struct MotionLimits {
  std::vector<std::string> names;        ///< for messages
  std::vector<double> max_velocity;      ///< > 0; +inf for none (acceleration still bounds)
  std::vector<double> max_acceleration;  ///< > 0 and finite
  std::vector<bool> wraps;               ///< angles in [-pi, pi) that wrap around (SO(2))

  std::size_t size() const { return max_velocity.size(); }
  /// Throws std::invalid_argument when the vectors disagree in size or a limit is not > 0
  /// (or an acceleration is infinite).
  void check() const;
};

/// b - a, with the shortest angular difference for wrapping variables.
Eigen::VectorXd pathDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                               const std::vector<bool>& wraps);

/// The state of a timed path at one instant.
struct PathSample {
  /// On the segment, from its first waypoint: sample(times()[i]) is waypoints[i], except
  /// that a wrapping variable may differ by whole turns where the waypoints wrap.
  Eigen::VectorXd position;
  Eigen::VectorXd velocity;
  Eigen::VectorXd acceleration;
};

/// A path with the time-optimal rest-at-corners timing described above.
class TimedPath {
 public:
  /// Directions closer than this (radians between unit directions) are one straight run.
  static constexpr double kCollinearTolerance = 1e-6;

  /// Times `waypoints` under `limits` (which must match their size). Throws
  /// std::invalid_argument on a size mismatch or bad limits.
  TimedPath(std::vector<Eigen::VectorXd> waypoints, MotionLimits limits);

  /// The time of each waypoint: 0 at the first, non-decreasing (equal across a zero-length
  /// segment). A single waypoint gets {0}; none gets {}.
  const std::vector<double>& times() const { return times_; }
  double duration() const { return times_.empty() ? 0.0 : times_.back(); }
  /// The motion at time t (clamped into [0, duration]).
  PathSample sample(double t) const;

 private:
  /// One straight run, rest to rest: segments [first, last) of the path.
  struct Run {
    std::size_t first = 0;
    std::size_t last = 0;
    double start_time = 0.0;
    double length = 0.0;        ///< of the path parameter s
    double peak_speed = 0.0;    ///< of s (below the speed limit on triangular profiles)
    double acceleration = 0.0;  ///< of s
    double duration = 0.0;
  };
  double timeAt(const Run& run, double s) const;
  void profileAt(const Run& run, double t, double& s, double& speed, double& accel) const;

  std::vector<Eigen::VectorXd> waypoints_;
  MotionLimits limits_;
  std::vector<Eigen::VectorXd> deltas_;  ///< per segment, pathDifference
  std::vector<double> lengths_;          ///< per segment, |delta|
  std::vector<double> arc_;              ///< per segment, s within its run where it starts
  std::vector<Run> runs_;
  std::vector<double> times_;
};

/// The least time to move a distance `length` from rest to rest with speed <= `velocity`
/// (may be +inf) and |acceleration| <= `acceleration`: length/v + v/a when length >= v²/a
/// (trapezoid), else 2·sqrt(length/a) (triangle).
double restToRestTime(double length, double velocity, double acceleration);

/// What TimingViolation found.
struct TimingViolation {
  std::size_t segment = 0;  ///< the segment (waypoint i to i + 1) where it shows
  int variable = -1;        ///< the variable at fault; -1 for the times themselves
  std::string what;         ///< for people, e.g. "l_elbow_flex_joint: mean velocity 3.6 > 3.3"
};

/// Checks that `times` are a feasible timing of `waypoints` as a motion along the segments
/// that rests at both ends and wherever the direction changes. Written apart from TimedPath
/// (it shares only pathDifference and restToRestTime) so that it can catch TimedPath's
/// mistakes. Each a necessary condition, with a relative slack of 1e-6:
///  - the times start at 0 and do not decrease, and nothing moves in no time;
///  - on every segment each variable's mean speed is within its velocity limit;
///  - between two stops each variable covers the total variation of its values no faster
///    than rest to rest allows, and so does every stretch from the first stop (from rest)
///    and to the last (to rest); holds on any path, so stops are found with a tolerance
///    looser than TimedPath's (the checker never assumes a stop TimedPath did not make);
///  - each straight run (TimedPath's rule) takes at least restToRestTime of its length
///    under the path parameter's limits min_j v_j/|d_j| and min_j a_j/|d_j|.
/// Returns the first violation, or nothing. Throws std::invalid_argument on bad limits.
std::optional<TimingViolation> checkTiming(const std::vector<Eigen::VectorXd>& waypoints,
                                           const std::vector<double>& times,
                                           const MotionLimits& limits);

}  // namespace refinery
