#pragma once
/// @file
/// An independent plan check: simulates a plan on the lifted Task (not on the grounding
/// the planners use) and names the first thing that goes wrong.

#include <cstddef>
#include <string>
#include <vector>

#include "refinery/task_planner.h"

namespace refinery::pddl {

class Task;

struct PlanValidation {
  bool valid = false;
  /// The index of the first failing step, or plan.size() when the goal is not reached
  /// (meaningful only when !valid).
  std::size_t failed_step = 0;
  /// Empty when valid; else e.g. "step 2 (pick-up b): precondition (clear b) does not hold"
  /// or "the goal is not reached: (on a b) does not hold".
  std::string message;
  /// Total cost (sum of action costs with :action-costs, else the number of steps), of
  /// the prefix that was executed.
  double cost = 0.0;
};

/// Simulates `plan` from the task's initial state (closed world; conditional effects are
/// evaluated in the state before the step; deletes happen before adds).
PlanValidation validatePlan(const Task& task, const std::vector<PlanStep>& plan);

/// Parses a plan in IPC format: one "(action arg ...)" per line, ';' comments, optional
/// "0.000: (...) [1]" time stamps and durations. Names are lower-cased. Throws PddlError
/// naming `source`:line:column for a line that is not a step.
std::vector<PlanStep> parsePlan(const std::string& text, const std::string& source = "<plan>");

}  // namespace refinery::pddl
