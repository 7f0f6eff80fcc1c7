#pragma once
/// @file
/// The arms of a robot, as its SRDF describes them: one per end effector whose parent
/// group is a chain. Domains act with them; pictures trace their tool frames.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "refinery/robot_model.h"

namespace refinery {

/// One arm: "left" for the SRDF group "left_arm".
struct ArmInfo {
  std::string name;           ///< the short name, e.g. "left" (a PDDL constant in domains)
  std::string group;          ///< the SRDF chain group, e.g. "left_arm"
  std::string tip_link;       ///< the link IK places (the tool frame)
  std::string gripper_group;  ///< the SRDF end effector's group ("" when none)
  /// Links that may touch an object the arm grasps: the subtree of the tip link's parent
  /// (palm, fingers, tool frame).
  std::vector<std::string> hand_links;
  /// The tool frame's axis that points at what it grasps (x for a PR2 gripper, z for a
  /// Panda hand): from the SRDF's hand, the direction from the tool frame's parent link to
  /// the tool frame, snapped to the nearest axis; x when that offset is zero.
  Eigen::Vector3d approach_axis = Eigen::Vector3d::UnitX();
};

/// The arms of `robot`. Throws ModelError when it has none.
std::vector<ArmInfo> findArms(const RobotModel& robot);

/// Makes `link` the arm's tool frame: its hand becomes the subtree of the link's parent,
/// and its approach axis the one inferred for that frame. Throws ModelError when the link
/// does not exist or does not hang below the arm's chain (IK could not place it).
void setToolFrame(ArmInfo& arm, const RobotModel& robot, const std::string& link);

/// The arm whose group is `group`, or null.
const ArmInfo* armOfGroup(const std::vector<ArmInfo>& arms, const std::string& group);

}  // namespace refinery
