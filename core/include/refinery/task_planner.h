#pragma once
/// @file
/// TaskPlanner: the symbolic planner interface.

#include <cstddef>
#include <string>
#include <vector>

#include "refinery/deadline.h"

namespace refinery {

namespace pddl {
class Task;
}

enum class TaskPlanStatus { Solved, Unsolvable, Timeout, Error };
const char* toString(TaskPlanStatus status);

/// One grounded action of a plan, e.g. {"grasp", {"left", "can1", "gp_can1"}}.
struct PlanStep {
  std::string action;
  std::vector<std::string> arguments;
  /// "(action arg1 arg2)", the IPC plan format.
  std::string toString() const;
  bool operator==(const PlanStep& other) const {
    return action == other.action && arguments == other.arguments;
  }
};

struct SearchStatistics {
  std::size_t expanded = 0;   ///< states whose successors were generated
  std::size_t evaluated = 0;  ///< states whose heuristic was computed
  std::size_t generated = 0;  ///< successor states produced
  double time_s = 0.0;        ///< wall time of the whole call
};

struct TaskPlanResult {
  TaskPlanStatus status = TaskPlanStatus::Error;
  std::vector<PlanStep> plan;
  double cost = 0.0;  ///< sum of action costs (plan length without action costs)
  SearchStatistics stats;
  std::string message;  ///< why it is not solved, for people
  /// Unsolvable: the goal atoms no sequence of actions can make true even ignoring deletes,
  /// e.g. "(at can1 target)", when the planner can tell (may be empty).
  std::vector<std::string> unreachable_goals;
  bool solved() const { return status == TaskPlanStatus::Solved; }
};

/// Thread-safety: one instance serves one thread; plan() may be called repeatedly.
class TaskPlanner {
 public:
  TaskPlanner() = default;
  TaskPlanner(const TaskPlanner&) = delete;
  TaskPlanner& operator=(const TaskPlanner&) = delete;
  virtual ~TaskPlanner();

  /// Finds a plan for `task` or says why there is none. Unsolvable when the search space
  /// was exhausted, Timeout when the deadline passed first. Never throws for an
  /// unsolvable or hard problem; throws PddlError only for a task it cannot represent.
  virtual TaskPlanResult plan(const pddl::Task& task, Deadline deadline) = 0;
};

}  // namespace refinery
