#include "refinery/plan_steps.h"

namespace refinery {

std::string PlanStepInfo::text() const {
  std::string out = "(" + action;
  for (const auto& argument : arguments) out += " " + argument.name;
  return out + ")";
}

const StepArgument* PlanStepInfo::withRole(std::string_view role) const {
  for (const auto& argument : arguments) {
    if (argument.role == role) return &argument;
  }
  return nullptr;
}

bool PlanStepInfo::binds(int parameter) const {
  for (const auto& argument : arguments) {
    if (argument.parameter == parameter && parameter >= 0) return true;
  }
  return false;
}

}  // namespace refinery
