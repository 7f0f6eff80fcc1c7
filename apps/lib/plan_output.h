#pragma once
// The JSON of `refinery plan --json`, shared by the CLI and the Python module's
// refinery.plan_pddl().

#include <nlohmann/json.hpp>

#include "refinery/task_planner.h"

namespace refinery::app {

/// {status, plan: [step, ...], cost, stats: {expanded, evaluated, generated, time_s}, message?}.
nlohmann::json taskPlanJson(const TaskPlanResult& result);

}  // namespace refinery::app
