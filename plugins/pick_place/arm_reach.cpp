#include "pick_place/arm_reach.h"

#include <algorithm>
#include <cmath>

#include "refinery/error.h"

namespace refinery {

ArmReach armReach(const RobotState& state, const ArmInfo& arm) {
  const RobotModel& model = state.model();
  const std::vector<RobotJoint>& joints = model.joints();
  // The joints from the tool frame up to the chain's base, tool frame first.
  std::vector<int> chain;
  const int base = model.linkIndex(model.group(arm.group).base_link);
  for (int link = model.linkIndex(arm.tip_link); link >= 0 && link != base;) {
    const int joint = model.links()[static_cast<std::size_t>(link)].parent_joint;
    if (joint < 0) break;
    chain.push_back(joint);
    link = joints[static_cast<std::size_t>(joint)].parent_link;
  }
  // The shoulder is the moving joint nearest the base; the arm is everything after it.
  int shoulder = -1;
  for (int joint : chain) {
    if (joints[static_cast<std::size_t>(joint)].type != JointType::Fixed) shoulder = joint;
  }
  if (shoulder < 0) throw Error("arm '" + arm.name + "': its chain has no moving joint");
  ArmReach reach;
  reach.shoulder =
      state.linkPose(joints[static_cast<std::size_t>(shoulder)].child_link).translation();
  for (int joint : chain) {
    if (joint == shoulder) break;
    reach.length += joints[static_cast<std::size_t>(joint)].origin.translation().norm();
  }
  return reach;
}

double reachAhead(const std::vector<ArmReach>& reaches, double height, double fraction) {
  if (reaches.empty()) return 0.0;
  double length = reaches.front().length;
  double rear = reaches.front().shoulder.x();
  double drop = 0.0;
  for (const ArmReach& r : reaches) {
    length = std::min(length, r.length);
    rear = std::min(rear, r.shoulder.x());
    drop = std::max(drop, std::abs(r.shoulder.z() - height));
  }
  const double radius = fraction * length;
  if (radius <= drop) return 0.0;
  return rear + std::sqrt(radius * radius - drop * drop);
}

}  // namespace refinery
