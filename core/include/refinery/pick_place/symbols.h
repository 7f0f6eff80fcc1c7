#pragma once
/// @file
/// The symbols of a pick-and-place problem and its PDDL problem text. Pose references are
/// named after what they refer to: gp_<object>_<arm> (a grasp of the object with the
/// arm), pd_<region>_<arm> (a putdown in the region with the arm), bp_start (where the
/// robot starts) and, with base motion, bp_<object> / bp_<region> (a base pose from which
/// the arms reach it).

#include <string>
#include <vector>

#include "refinery/pick_place/problem.h"

namespace refinery {

/// One arm of the robot as the domain sees it: "left" for the SRDF group "left_arm".
struct ArmInfo {
  std::string name;           ///< the PDDL constant, e.g. "left"
  std::string group;          ///< the SRDF chain group, e.g. "left_arm"
  std::string tip_link;       ///< the link IK places (the tool frame)
  std::string gripper_group;  ///< the SRDF end effector's group ("" when none)
  /// Links that may touch an object the arm grasps: the subtree of the tip link's parent
  /// (palm, fingers, tool frame).
  std::vector<std::string> hand_links;
};

std::string graspSymbol(const std::string& object, const std::string& arm);
std::string putdownSymbol(const std::string& region, const std::string& arm);
std::string baseSymbol(const std::string& target);  ///< "bp_" + target
inline const char* startBaseSymbol() {
  return "bp_start";
}

/// The PDDL problem for `problem` with the given arms, plus `extra_facts` (learned
/// failure facts such as "(obstructs can2 gp_can1_left can1)") in the initial state.
std::string pickPlaceProblemPddl(const PickPlaceProblem& problem, const std::vector<ArmInfo>& arms,
                                 const std::vector<std::string>& extra_facts);

}  // namespace refinery
