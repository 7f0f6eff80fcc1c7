#pragma once
/// @file
/// The symbols of a pick-and-place problem and its PDDL problem text. Pose references are
/// named after what they refer to: gp_<object>_<arm> (a grasp of the object with the
/// arm), pd_<region>_<arm> (a putdown in the region with the arm), bp_start (where the
/// robot starts) and, with base motion, bp_<object> / bp_<region> (a base pose from which
/// the arms reach it).

#include <string>
#include <vector>

#include "pick_place/problem.h"
#include "refinery/arms.h"

namespace refinery {

std::string graspSymbol(const std::string& object, const std::string& arm);
std::string putdownSymbol(const std::string& region, const std::string& arm);
std::string baseSymbol(const std::string& target);  ///< "bp_" + target
inline const char* startBaseSymbol() {
  return "bp_start";
}

/// The parameter type of a pose reference symbol ("gp_can1_left" -> "grasp_pose_left").
std::string parameterTypeOf(const std::string& symbol, const std::vector<ArmInfo>& arms);
/// The family whose sampler entry also serves `type` (Pipeline::loadSamplers): grasp_pose
/// for grasp_pose_left, putdown_pose for putdown_pose_right; base_pose is its own.
std::string parameterFamilyOf(const std::string& type);

/// The base pose symbol from which `target` is reached in `problem`.
std::string reachingBase(const PickPlaceProblem& problem, const std::string& target);
/// Whether the problem offers `arm` a grasp or putdown at `target` (problem.arms_reaching;
/// every arm for a target the base moves to, and when reach was not decided).
bool armReaches(const PickPlaceProblem& problem, const std::string& arm, const std::string& target);

/// The PDDL problem for `problem` with the given arms, plus `extra_facts` (learned
/// failure facts such as "(obstructs can2 gp_can1_left can1)") in the initial state.
std::string pickPlaceProblemPddl(const PickPlaceProblem& problem, const std::vector<ArmInfo>& arms,
                                 const std::vector<std::string>& extra_facts);

}  // namespace refinery
