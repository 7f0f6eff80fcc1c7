#pragma once
/// @file
/// The symbolic plan as samplers see it: typed steps, never parsed strings. A domain plugin
/// describes each action of a plan as a PlanStepInfo: the action's name and its arguments,
/// each with its PDDL type, the plan parameter it binds (if it is a continuous one) and a
/// role from the small vocabulary below, so that a sampler's features can ask for "the
/// object this grasp holds" or "the base pose this step acts from" in any domain that
/// provides those roles (Domain::planRoles()).

#include <string>
#include <string_view>
#include <vector>

namespace refinery {

/// The roles a domain may give step arguments and plan parameters.
namespace roles {
inline constexpr std::string_view kObject = "object";    ///< the object the step moves
inline constexpr std::string_view kGrasp = "grasp";      ///< how the hand takes the object
inline constexpr std::string_view kPlace = "place";      ///< how the object is put down
inline constexpr std::string_view kBase = "base";        ///< the base pose the step acts from
inline constexpr std::string_view kArm = "arm";          ///< the arm that acts
inline constexpr std::string_view kSupport = "support";  ///< what the object is put on
}  // namespace roles

/// One argument of a plan step.
struct StepArgument {
  std::string name;    ///< the PDDL object, e.g. "can1" or "gp_can1_left"
  std::string type;    ///< its PDDL type, e.g. "obj" or "grasp_pose"
  std::string role;    ///< one of roles:: ("" when it has none)
  int parameter = -1;  ///< the index of the plan parameter it is, or -1
};

/// One action of the symbolic plan, typed.
struct PlanStepInfo {
  std::string action;  ///< e.g. "grasp"
  std::vector<StepArgument> arguments;

  /// "(grasp left can1 gp_can1_left bp_start)"
  std::string text() const;
  /// The first argument with `role`, or null.
  const StepArgument* withRole(std::string_view role) const;
  /// Whether one of the arguments is plan parameter `parameter`.
  bool binds(int parameter) const;
};

}  // namespace refinery
