#pragma once
/// @file
/// How the scenario generators (paper scenarios, `obstructed_pick_place`, the stack `tower`)
/// start the robot, chosen from its model rather than from group or joint names:
///   - every arm the domain found starts in one named state of its chain group: the one the
///     problem's `arm_state:` names if given (every arm must have it), else the first of
///     `untucked`, `ready` that the group has, else the group's first group_state in the
///     SRDF, else none (the URDF's neutral position: zero clamped into the limits, or the
///     SRDF's `default` state);
///   - a one-variable SRDF group `torso` is lifted to 0.3 (clamped into its limits); a robot
///     without one has no torso set;
///   - a robot with a `base` group stands at the origin (or wherever the generator puts it);
///     one without gets no base pose at all.
/// pr2_lite and the shipped real PR2 have `untucked` and a torso group: both arms untucked,
/// torso 0.3, as before this was read from the model.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "refinery/arms.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"

namespace refinery {

/// The generators' start, decided once per problem from the model (robotStart).
struct RobotStart {
  std::vector<std::pair<std::string, std::string>> arm_states;  ///< (arm group, group_state)
  std::string torso_joint;  ///< the torso's variable; "" when the robot has none
  double torso = 0.3;       ///< its value
  bool mobile_base = true;  ///< false: a fixed-base robot, no base pose in the scene
};

/// The robot the generators build for: the run's model and the arms the domain found. A
/// null model (unit tests, the fuzzer) starts nothing but the base, at the origin.
struct GeneratorRobot {
  std::shared_ptr<const RobotModel> model;
  std::vector<ArmInfo> arms;
};

/// The state the rule above picks for `group`, or "" when the group has none. `requested`
/// non-empty: that state, which must exist (throws ModelError naming it, as the SRDF lacks it).
std::string armStartState(const RobotModel& model, const std::string& group,
                          const std::string& requested = "");

/// The start of `robot` (see the file comment); `arm_state` as armStartState's `requested`.
RobotStart robotStart(const GeneratorRobot& robot, const std::string& arm_state = "");

/// The scene's robot section for that start with the base at `base` (x, y, theta; ignored
/// for a fixed-base robot, which gets none).
SceneRobotInit sceneRobotInit(const RobotStart& start,
                              const Eigen::Vector3d& base = Eigen::Vector3d::Zero());

/// The robot's state at that start, its base at the origin (to measure the arms' reach).
RobotState startState(const std::shared_ptr<const RobotModel>& model, const RobotStart& start);

}  // namespace refinery
