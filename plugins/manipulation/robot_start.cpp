#include "manipulation/robot_start.h"

#include <algorithm>

#include "refinery/error.h"
#include "refinery/srdf.h"

namespace refinery {

namespace {

// The states the generators prefer, in order: pr2_lite's and the PR2's arms out to the sides
// above the table, then the name MoveIt configurations (franka_ros, the Panda) use for an
// arm raised in front.
const char* const kPreferredStates[] = {"untucked", "ready"};

/// The SRDF group that lifts the arms: a group `torso` of one variable, -1 without one.
int torsoVariable(const RobotModel& model) {
  if (!model.hasGroup("torso")) return -1;
  const JointGroup& torso = model.group("torso");
  return torso.variables.size() == 1 ? torso.variables.front() : -1;
}

}  // namespace

std::string armStartState(const RobotModel& model, const std::string& group,
                          const std::string& requested) {
  if (!requested.empty()) {
    model.groupState(group, requested);  // throws, naming the state to add, when missing
    return requested;
  }
  std::vector<std::string> states;  // the group's, in SRDF order
  for (const SrdfGroupState& state : model.srdf().group_states) {
    if (state.group == group) states.push_back(state.name);
  }
  for (const char* preferred : kPreferredStates) {
    if (std::find(states.begin(), states.end(), preferred) != states.end()) return preferred;
  }
  return states.empty() ? std::string() : states.front();
}

RobotStart robotStart(const GeneratorRobot& robot, const std::string& arm_state) {
  RobotStart start;
  if (!robot.model) return start;
  const RobotModel& model = *robot.model;
  for (const ArmInfo& arm : robot.arms) {
    const std::string state = armStartState(model, arm.group, arm_state);
    if (!state.empty()) start.arm_states.emplace_back(arm.group, state);
  }
  const int torso = torsoVariable(model);
  if (torso >= 0) {
    const VariableLimits& limits = model.variableLimits()[static_cast<std::size_t>(torso)];
    start.torso_joint = model.variableNames()[static_cast<std::size_t>(torso)];
    if (limits.bounded) start.torso = std::clamp(start.torso, limits.lower, limits.upper);
  }
  // As the domain decides it (pick_place_domain.cpp): without a base group nothing moves it.
  start.mobile_base = model.hasGroup("base");
  return start;
}

SceneRobotInit sceneRobotInit(const RobotStart& start, const Eigen::Vector3d& base) {
  SceneRobotInit init;
  if (start.mobile_base) init.base = base;
  if (!start.torso_joint.empty()) {
    init.torso = start.torso;
    init.torso_joint = start.torso_joint;
  }
  init.group_states = start.arm_states;
  return init;
}

RobotState startState(const std::shared_ptr<const RobotModel>& model, const RobotStart& start) {
  // The order Scene::applyRobotInit uses: group states, then the torso.
  RobotState state(model);
  for (const auto& [group, name] : start.arm_states) {
    for (const auto& [variable, value] : model->groupState(group, name))
      state.setPosition(variable, value);
  }
  if (!start.torso_joint.empty()) state.setPosition(start.torso_joint, start.torso);
  return state;
}

}  // namespace refinery
