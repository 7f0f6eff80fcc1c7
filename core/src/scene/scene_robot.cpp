// The parts of Scene and SceneState that read the robot model.
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "refinery/error.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"

namespace refinery {

namespace {

/// Runs `apply`; a robot-model error (unknown group, state or joint) is the scene's fault:
/// rethrown naming the scene file and the key that asked for it.
template <class Apply>
void asSceneKey(const std::filesystem::path& scene, const std::string& key, Apply&& apply) {
  try {
    apply();
  } catch (const ModelError& e) {
    throw ModelError((scene.empty() ? std::string("scene") : scene.string()) + ": " + key + ": " +
                     e.what());
  }
}

}  // namespace

void Scene::applyRobotInit(RobotState& state) const {
  const RobotModel& model = state.model();
  // (C++17 lambdas cannot capture structured bindings: plain pairs here.)
  for (const auto& entry : robot_.group_states) {
    asSceneKey(source_, "robot.group_states." + entry.first, [&] {
      for (const auto& [variable, value] : model.groupState(entry.first, entry.second))
        state.setPosition(variable, value);
    });
  }
  for (const auto& entry : robot_.joints) {
    asSceneKey(source_, "robot.joints." + entry.first, [&] {
      // A value outside the URDF's limits would start the robot where no planner may
      // return it (OMPL refuses such a start): the scene's fault, said here.
      const int variable = model.variableIndex(entry.first);
      if (variable >= 0) {
        const VariableLimits& limits = model.variableLimits()[variable];
        if (limits.bounded && (entry.second < limits.lower || entry.second > limits.upper)) {
          throw ModelError(fmt::format("{:g} is outside the joint's limits [{:g}, {:g}]",
                                       entry.second, limits.lower, limits.upper));
        }
      }
      state.setPosition(entry.first, entry.second);
    });
  }
  if (robot_.torso) {
    asSceneKey(source_, "robot.torso", [&] {
      if (!robot_.torso_joint.empty()) return state.setPosition(robot_.torso_joint, *robot_.torso);
      // Which joint lifts the torso is the robot's to say (its SRDF), not the scene's.
      if (model.hasGroup("torso") && model.group("torso").variables.size() == 1)
        return state.setPosition(model.group("torso").variables.front(), *robot_.torso);
      throw ModelError("robot '" + model.name() +
                       "' has no SRDF group 'torso' of one joint; name the joint with "
                       "robot.torso_joint");
    });
  }
  if (robot_.base) {
    for (const RobotJoint& joint : model.joints()) {
      if (joint.type != JointType::Planar || joint.first_variable < 0) continue;
      for (int k = 0; k < 3; ++k) state.setPosition(joint.first_variable + k, (*robot_.base)[k]);
      return;
    }
    // No planar joint: a group of three variables x, y, theta (e.g. prismatic, prismatic,
    // continuous joints) moves the base.
    if (model.hasGroup(robot_.base_group) && model.group(robot_.base_group).variables.size() == 3) {
      const auto& variables = model.group(robot_.base_group).variables;
      for (std::size_t k = 0; k < 3; ++k)
        state.setPosition(variables[k], (*robot_.base)[static_cast<int>(k)]);
      return;
    }
    throw ModelError("scene " + source_.string() + ": robot.base is given but robot '" +
                     model.name() + "' has neither a planar base joint nor a group '" +
                     robot_.base_group + "' of three variables (x, y, theta)");
  }
}

Pose SceneState::worldPose(const std::string& body, const RobotState* robot) const {
  const std::size_t i = index(body);
  const auto& a = attachments_[i];
  if (!a || robot == nullptr) return poses_[i];
  const int link = robot->model().linkIndex(a->link);
  if (link < 0)
    throw ModelError("scene body '" + body + "' is attached to '" + a->link + "', which robot '" +
                     robot->model().name() + "' does not have");
  return robot->linkPose(link) * a->link_T_object;
}

}  // namespace refinery
