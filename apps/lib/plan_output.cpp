#include "plan_output.h"

namespace refinery::app {

nlohmann::json taskPlanJson(const TaskPlanResult& result) {
  nlohmann::json j;
  j["status"] = toString(result.status);
  j["plan"] = nlohmann::json::array();
  for (const auto& step : result.plan) j["plan"].push_back(step.toString());
  j["cost"] = result.cost;
  j["stats"] = {{"expanded", result.stats.expanded},
                {"evaluated", result.stats.evaluated},
                {"generated", result.stats.generated},
                {"time_s", result.stats.time_s}};
  if (!result.message.empty()) j["message"] = result.message;
  return j;
}

}  // namespace refinery::app
