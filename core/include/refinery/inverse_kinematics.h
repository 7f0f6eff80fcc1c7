#pragma once
/// @file
/// Numerical inverse kinematics for a joint group: damped least squares with adaptive
/// damping (Levenberg-Marquardt), steps clamped into the joint limits, random restarts.

#include <memory>
#include <string>

#include <Eigen/Core>

#include "refinery/deadline.h"
#include "refinery/geometry.h"

namespace refinery {

class RobotModel;
class Rng;

struct IkOptions {
  /// The link whose pose is solved for; empty means the group's tip_link.
  std::string tip_link;
  /// tip_link_T_tool: the target is the pose of this frame fixed to the tip link.
  Pose tip_offset = Pose::Identity();
  double position_tolerance = 1e-4;     ///< metres
  double orientation_tolerance = 1e-3;  ///< radians
  /// False: only the position is solved for (orientation is free).
  bool orientation = true;
  int max_iterations = 20;  ///< per attempt
  /// Attempts in all: the first starts at the seed, the others at random configurations.
  int max_attempts = 100;
  /// Largest change of one variable in one step (radians or metres), for stability.
  double max_step = 0.5;
};

enum class IkStatus { Solved, NotSolved, Timeout };

/// "solved", "not solved" or "timeout".
const char* toString(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::NotSolved;
  /// Every robot variable: the seed's values with the group's replaced by the solution (the
  /// best configuration found when not solved).
  Eigen::VectorXd positions;
  int iterations = 0;  ///< over all attempts
  int attempts = 0;
  double position_error = 0.0;     ///< metres, at `positions`
  double orientation_error = 0.0;  ///< radians, at `positions`
  bool solved() const { return status == IkStatus::Solved; }
};

/// Solves for one group's variables; the other variables keep the seed's values. Reusable
/// and const: one solver may serve many threads (each with its own Rng).
class IkSolver {
 public:
  /// Throws ModelError for an unknown group or tip link, or a group without variables.
  IkSolver(std::shared_ptr<const RobotModel> model, const std::string& group,
           IkOptions options = {});
  ~IkSolver();
  IkSolver(IkSolver&&) noexcept;
  IkSolver& operator=(IkSolver&&) noexcept;

  /// `target` is the world pose wanted for the tip (with its offset); `seed` holds every
  /// robot variable (RobotState::positions()).
  IkResult solve(const Pose& target, const Eigen::VectorXd& seed, Rng& rng,
                 Deadline deadline = Deadline::never()) const;

  const IkOptions& options() const;
  const RobotModel& model() const;
  /// World pose of the tip (with its offset) at `positions`.
  Pose tipPose(const Eigen::VectorXd& positions) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace refinery
