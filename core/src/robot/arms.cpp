// The arms of a robot, from its SRDF end effectors, as MoveIt's setup assistant writes
// them: the arm group named by parent_group, or (where it is omitted) the chain that ends
// at or above the end effector's parent link; the tool frame a link of the hand.
#include <algorithm>
#include <functional>
#include <optional>

#include "refinery/arms.h"
#include "refinery/error.h"

namespace refinery {

namespace {

int parentLink(const RobotModel& robot, int link) {
  const int joint = robot.links()[static_cast<std::size_t>(link)].parent_joint;
  return joint < 0 ? -1 : robot.joints()[static_cast<std::size_t>(joint)].parent_link;
}

bool isAncestorOrSelf(const RobotModel& robot, int ancestor, int link) {
  for (int l = link; l >= 0; l = parentLink(robot, l))
    if (l == ancestor) return true;
  return false;
}

// The chain group an end effector without parent_group hangs from: a chain whose tip is
// the parent link, above it (a wrist, with the palm below) or in the hand below it; the
// shortest such chain (MoveIt SRDFs also list "arm_and_torso" chains to the same wrist).
const JointGroup* armChainOf(const RobotModel& robot, const EndEffector& ee) {
  const int parent = robot.linkIndex(ee.parent_link);
  const JointGroup* best = nullptr;
  for (const JointGroup& group : robot.groups()) {
    if (group.tip_link.empty() || group.variables.empty()) continue;
    const int tip = robot.linkIndex(group.tip_link);
    if (tip < 0 || !(isAncestorOrSelf(robot, tip, parent) || isAncestorOrSelf(robot, parent, tip)))
      continue;
    if (best == nullptr || group.variables.size() < best->variables.size()) best = &group;
  }
  return best;
}

bool isToolFrameName(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(), ::tolower);
  for (const char* word : {"tool", "tcp", "grasp"})
    if (name.find(word) != std::string::npos) return true;
  return false;
}

// A frame of the hand that says where grasps are centred: a link without geometry, fixed
// to the hand (reached from `hand` through fixed joints only), named like a tool frame
// (PR2's r_gripper_tool_frame, Panda's panda_grasptarget, "*_tcp").
std::optional<int> toolFrameBelow(const RobotModel& robot, int hand) {
  std::optional<int> found;
  std::function<void(int)> visit = [&](int link) {
    const RobotLink& l = robot.links()[static_cast<std::size_t>(link)];
    if (!found && l.collision.empty() && isToolFrameName(l.name)) found = link;
    for (int j : l.child_joints) {
      const RobotJoint& joint = robot.joints()[static_cast<std::size_t>(j)];
      if (joint.type == JointType::Fixed) visit(joint.child_link);
    }
  };
  visit(hand);
  return found;
}

std::string exampleEndEffector(const RobotModel& robot) {
  for (const JointGroup& group : robot.groups())
    if (!group.tip_link.empty())
      return "<end_effector name=\"" + group.name + "_eef\" parent_link=\"" + group.tip_link +
             "\" group=\"" + group.name + "_gripper\" parent_group=\"" + group.name + "\"/>";
  return "<group name=\"arm\"><chain base_link=\"BASE\" tip_link=\"WRIST\"/></group> and "
         "<end_effector name=\"eef\" parent_link=\"WRIST\" group=\"gripper\" "
         "parent_group=\"arm\"/>";
}

// The tool frame's offset from its parent, in the tool frame, snapped to the nearest
// signed axis: grippers put their tool frame ahead of the palm, along the approach.
Eigen::Vector3d approachAxisOf(const RobotModel& robot, int tool) {
  const int joint = robot.links()[static_cast<std::size_t>(tool)].parent_joint;
  if (joint < 0) return Eigen::Vector3d::UnitX();
  const Pose& origin = robot.joints()[static_cast<std::size_t>(joint)].origin;
  const Eigen::Vector3d offset = origin.linear().transpose() * origin.translation();
  if (offset.norm() < 1e-6) return Eigen::Vector3d::UnitX();
  Eigen::Index axis = 0;
  offset.cwiseAbs().maxCoeff(&axis);
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  out[axis] = offset[axis] > 0 ? 1.0 : -1.0;
  return out;
}

}  // namespace

std::vector<ArmInfo> findArms(const RobotModel& robot) {
  std::vector<ArmInfo> arms;
  const std::string srdf = robot.srdfPath().empty() ? "no SRDF" : robot.srdfPath().string();
  for (const auto& ee : robot.endEffectors()) {
    const JointGroup* group = nullptr;
    if (!ee.parent_group.empty()) {
      group = &robot.group(ee.parent_group);
    } else if ((group = armChainOf(robot, ee)) == nullptr) {
      throw ModelError(srdf + ": end_effector '" + ee.name +
                       "': no chain group ends at or above '" + ee.parent_link +
                       "'; add parent_group=\"ARM\" naming its arm's chain");
    }
    if (group->tip_link.empty()) continue;  // a gripper on a non-chain group: not an arm
    ArmInfo arm;
    arm.group = group->name;
    arm.name = group->name;
    const auto suffix = arm.name.rfind("_arm");
    if (suffix != std::string::npos && suffix + 4 == arm.name.size()) arm.name.resize(suffix);
    // The tool frame: the chain's tip when the chain reaches into the hand (pr2_lite's
    // ends at l_gripper_tool_frame), else a tool frame fixed to the hand, else the tip.
    const int chain_tip = robot.linkIndex(group->tip_link);
    const int hand = robot.linkIndex(ee.parent_link);
    int tool = chain_tip;
    if (isAncestorOrSelf(robot, chain_tip, hand) || !isToolFrameName(group->tip_link)) {
      if (const auto frame = toolFrameBelow(robot, hand)) tool = *frame;
    }
    arm.gripper_group = ee.group;
    setToolFrame(arm, robot, robot.links()[static_cast<std::size_t>(tool)].name);
    arms.push_back(arm);
  }
  if (arms.empty()) {
    throw ModelError("robot '" + robot.name() + "' (" + srdf +
                     "): no arm found: the SRDF needs an end_effector on each arm's chain, "
                     "e.g. " +
                     exampleEndEffector(robot));
  }
  return arms;
}

void setToolFrame(ArmInfo& arm, const RobotModel& robot, const std::string& link) {
  const int tool = robot.linkIndex(link);
  const std::string where = "arm '" + arm.name + "' (group " + arm.group + ")";
  if (tool < 0) throw ModelError(where + ": tool frame '" + link + "' is not a link of the robot");
  const JointGroup& group = robot.group(arm.group);
  const int chain_tip = robot.linkIndex(group.tip_link);
  // Below the chain's tip, or on the chain past its base: where the arm's joints move it.
  const int chain_base = robot.linkIndex(group.base_link);
  const bool on_chain = isAncestorOrSelf(robot, tool, chain_tip) && tool != chain_base &&
                        isAncestorOrSelf(robot, chain_base, tool);
  if (!isAncestorOrSelf(robot, chain_tip, tool) && !on_chain)
    throw ModelError(where + ": tool frame '" + link + "' is not on or below the chain's tip '" +
                     group.tip_link + "'");
  arm.tip_link = link;
  arm.approach_axis = approachAxisOf(robot, tool);
  // The hand: everything below the tool frame's parent link (the palm).
  const int palm = parentLink(robot, tool) >= 0 ? parentLink(robot, tool) : tool;
  arm.hand_links.clear();
  std::function<void(int)> collect = [&](int l) {
    arm.hand_links.push_back(robot.links()[static_cast<std::size_t>(l)].name);
    for (int j : robot.links()[static_cast<std::size_t>(l)].child_joints)
      collect(robot.joints()[static_cast<std::size_t>(j)].child_link);
  };
  collect(palm);
}

const ArmInfo* armOfGroup(const std::vector<ArmInfo>& arms, const std::string& group) {
  for (const auto& arm : arms) {
    if (arm.group == group) return &arm;
  }
  return nullptr;
}

}  // namespace refinery
