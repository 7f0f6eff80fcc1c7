#include <functional>

#include "refinery/error.h"
#include "refinery/pick_place/pick_place_refinement.h"

namespace refinery {

std::vector<ArmInfo> findArms(const RobotModel& robot) {
  std::vector<ArmInfo> arms;
  for (const auto& ee : robot.endEffectors()) {
    if (!robot.hasGroup(ee.parent_group)) continue;
    const JointGroup& group = robot.group(ee.parent_group);
    if (group.tip_link.empty()) continue;
    ArmInfo arm;
    arm.group = group.name;
    arm.name = group.name;
    const auto suffix = arm.name.rfind("_arm");
    if (suffix != std::string::npos && suffix + 4 == arm.name.size()) arm.name.resize(suffix);
    arm.tip_link = group.tip_link;
    arm.gripper_group = ee.group;
    // The hand: everything below the tip's parent link (the palm).
    const int tip = robot.linkIndex(group.tip_link);
    int palm = tip;
    if (tip >= 0 && robot.links()[tip].parent_joint >= 0) {
      palm = robot.joints()[robot.links()[tip].parent_joint].parent_link;
    }
    std::function<void(int)> collect = [&](int link) {
      arm.hand_links.push_back(robot.links()[link].name);
      for (int j : robot.links()[link].child_joints) collect(robot.joints()[j].child_link);
    };
    if (palm >= 0) collect(palm);
    arms.push_back(arm);
  }
  if (arms.empty()) {
    throw ModelError(
        "robot '" + robot.name() +
        "': no arm found (the SRDF needs an end_effector whose parent_group is a chain)");
  }
  return arms;
}

std::string parameterTypeOf(const std::string& symbol, const std::vector<ArmInfo>& arms) {
  auto armSuffix = [&](const std::string& s) -> std::string {
    for (const auto& arm : arms) {
      const std::string tail = "_" + arm.name;
      if (s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0)
        return arm.name;
    }
    return "";
  };
  if (symbol.rfind("gp_", 0) == 0) return "grasp_pose_" + armSuffix(symbol);
  if (symbol.rfind("pd_", 0) == 0) return "putdown_pose_" + armSuffix(symbol);
  if (symbol.rfind("bp_", 0) == 0) return "base_pose";
  throw Error("'" + symbol +
              "' is not a pose reference of the pick-place domain (gp_, pd_ or bp_)");
}

}  // namespace refinery
