#include "self_clearance_scope.h"

#include <algorithm>

#include "refinery/robot_model.h"

namespace refinery::detail {

SelfClearanceScope::SelfClearanceScope(const RobotModel* robot,
                                       const std::vector<std::string>& groups)
    : everywhere_(groups.empty()) {
  if (everywhere_ || robot == nullptr) return;
  // Which named group each variable belongs to (the first that names it).
  std::vector<int> group_of_variable(static_cast<std::size_t>(robot->variableCount()), -1);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    for (int v : robot->group(groups[g]).variables) {
      int& slot = group_of_variable[static_cast<std::size_t>(v)];
      if (slot < 0) slot = static_cast<int>(g);
    }
  }
  const auto& links = robot->links();
  const auto& joints = robot->joints();
  group_of_link_.assign(links.size(), -1);
  for (std::size_t l = 0; l < links.size(); ++l) {
    // Up the tree from the link: the first joint with a variable in a named group.
    for (int joint = links[l].parent_joint; joint >= 0;
         joint =
             links[static_cast<std::size_t>(joints[static_cast<std::size_t>(joint)].parent_link)]
                 .parent_joint) {
      const RobotJoint& j = joints[static_cast<std::size_t>(joint)];
      const int v = j.mimic ? joints[static_cast<std::size_t>(j.mimic->joint)].first_variable
                            : j.first_variable;
      if (v >= 0 && group_of_variable[static_cast<std::size_t>(v)] >= 0) {
        group_of_link_[l] = group_of_variable[static_cast<std::size_t>(v)];
        break;
      }
    }
  }
}

int SelfClearanceScope::groupOfLink(int link) const {
  if (link < 0 || static_cast<std::size_t>(link) >= group_of_link_.size()) return -1;
  return group_of_link_[static_cast<std::size_t>(link)];
}

bool SelfClearanceScope::applies(const Body& a, const Body& b) const {
  if (everywhere_) return true;
  const int ga = groupOfLink(a.isLink() ? a.link : a.attached_link);
  const int gb = groupOfLink(b.isLink() ? b.link : b.attached_link);
  if (ga < 0 || gb < 0) return false;
  // A held object keeps the clearance from its own arm too: it swings with the hand past
  // that arm's elbow and shoulder as the other arm's parts do (clutter: a held stick grazed
  // its own shoulder between two checked states). The hand that holds it touches it by
  // design; the world allows those pairs while it is held.
  return ga != gb || a.attached_link >= 0 || b.attached_link >= 0;
}

}  // namespace refinery::detail
