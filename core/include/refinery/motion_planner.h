#pragma once
/// @file
/// MotionPlanner: plans a collision-free path for one joint group.

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "refinery/collision_world.h"
#include "refinery/deadline.h"
#include "refinery/robot_state.h"

namespace refinery {

struct MotionRequest {
  /// The joint group that moves (e.g. "left_arm", "base"); the other variables stay at
  /// their values in `start_state`.
  std::string group;
  /// Full robot state at the start; its group values are the path's first point.
  RobotState start_state;
  /// Goal values of the group's variables, in the group's variable order.
  Eigen::VectorXd goal;
};

enum class MotionStatus { Solved, NoSolution, Timeout, InvalidStart, InvalidGoal, Error };
const char* toString(MotionStatus status);

struct MotionPlanResult {
  MotionStatus status = MotionStatus::Error;
  /// Waypoints of the group's variables, start first and goal last (when solved).
  std::vector<Eigen::VectorXd> path;
  double planning_time_s = 0.0;
  /// The part of planning_time_s spent shortening the path found and re-checking it (0 for
  /// a planner that does not simplify, or a direct motion).
  double simplify_time_s = 0.0;
  std::size_t states_checked = 0;
  /// What collided at an invalid start or goal (feeds symbolic failure facts).
  CollisionReport collisions;
  std::string message;
  bool solved() const { return status == MotionStatus::Solved; }
};

/// Thread-safety: one instance serves one thread; the world passed in is used only during
/// the call and is left with the robot at an unspecified state.
class MotionPlanner {
 public:
  MotionPlanner() = default;
  MotionPlanner(const MotionPlanner&) = delete;
  MotionPlanner& operator=(const MotionPlanner&) = delete;
  virtual ~MotionPlanner();

  /// Plans in `world`. Failures and timeouts are statuses, never exceptions.
  virtual MotionPlanResult plan(const MotionRequest& request, CollisionWorld& world,
                                Deadline deadline) = 0;
};

}  // namespace refinery
