// The arms of a robot, from its SRDF end effectors.
#include <functional>

#include "refinery/arms.h"
#include "refinery/error.h"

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

const ArmInfo* armOfGroup(const std::vector<ArmInfo>& arms, const std::string& group) {
  for (const auto& arm : arms) {
    if (arm.group == group) return &arm;
  }
  return nullptr;
}

}  // namespace refinery
