#pragma once
// SelfClearanceScope: which pairs of robot parts must keep `self_padding` apart
// (collision_settings.h). With no `self_padding_groups`, every pair. With groups named
// (`[left_arm, right_arm]`), only two parts moved by different ones of them: an arm's links,
// and what its hand holds, against the other arm's; and what a hand holds against its own
// arm's links. A robot's own close fits (pr2_lite's
// shoulder beside its torso) then stay judged by their bare shapes, while the two arms, which plan
// one after the other, keep a margin the final check's step cannot eat.

#include <string>
#include <vector>

#include "body_table.h"

namespace refinery {
class RobotModel;
}

namespace refinery::detail {

class SelfClearanceScope {
 public:
  /// Every pair when `groups` is empty; `robot` must have every group named (the settings'
  /// parser checks it).
  SelfClearanceScope(const RobotModel* robot, const std::vector<std::string>& groups);

  /// Whether the two robot parts (links, or objects attached to links) keep self_padding.
  bool applies(const Body& a, const Body& b) const;

 private:
  /// The named group a link moves with: the nearest joint above it that is one of a named
  /// group's; -1 for none (a base, a torso, or a robot without named groups).
  int groupOfLink(int link) const;

  bool everywhere_ = true;
  std::vector<int> group_of_link_;  // by link index
};

}  // namespace refinery::detail
