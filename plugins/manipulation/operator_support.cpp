#include "manipulation/operator_support.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "manipulation/world_sync.h"

namespace refinery::detail {

std::string describe(const CollisionReport& report) {
  std::string out;
  for (const auto& c : report.contacts)
    out += (out.empty() ? "" : ", ") + c.body_a + " ~ " + c.body_b;
  return out.empty() ? "nothing named" : out;
}

MotionPlanResult planMotion(ManipulationResources& res, const std::string& group,
                            const RobotState& start, const Eigen::VectorXd& goal,
                            OperatorResult& out) {
  MotionRequest request{group, start, goal};
  const auto t0 = std::chrono::steady_clock::now();
  MotionPlanResult result = res.motion_planner->plan(request, *res.world, res.deadline);
  ++out.planner_calls;
  out.planner_time_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.collision_checks += result.states_checked;
  if (result.status == MotionStatus::InvalidStart && out.trajectories.empty())
    out.start_invalid = true;
  if (!result.solved() && result.collisions.contacts.empty()) {
    const JointGroup& g = start.model().group(group);
    if (auto report = checkSegment(*res.world, start, g, start.groupPositions(g), goal,
                                   res.settings.check_step, &out.collision_checks)) {
      result.collisions = *report;
    }
  }
  return result;
}

Trajectory makeTrajectory(const std::string& action, const std::string& phase,
                          const RobotState& robot, const SceneState& scene,
                          const std::string& group, std::vector<Eigen::VectorXd> waypoints,
                          const std::string& object, const std::string& arm_group) {
  Trajectory t;
  t.action = action;
  t.phase = phase;
  t.group = group;
  const JointGroup& g = robot.model().group(group);
  for (int v : g.variables) t.joint_names.push_back(robot.model().variableNames()[v]);
  t.waypoints = std::move(waypoints);
  for (const auto& body : scene.scene().bodies()) {
    if (const auto* a = scene.attachment(body.name)) t.attached.emplace_back(body.name, a->link);
  }
  if (!object.empty()) t.notes[kNoteObject] = object;
  if (!arm_group.empty()) t.notes[kNoteArmGroup] = arm_group;
  t.start = std::make_shared<const GeometricState>(GeometricState{robot, scene});
  return t;
}

bool postureCollision(const CollisionReport& report, const RobotModel& robot, const ArmInfo& arm) {
  const auto posture_link = [&](const std::string& body) {
    return robot.linkIndex(body) >= 0 &&
           std::find(arm.hand_links.begin(), arm.hand_links.end(), body) == arm.hand_links.end();
  };
  for (const Contact& c : report.contacts)
    if (posture_link(c.body_a) || posture_link(c.body_b)) return true;
  return false;
}

RobotState randomArmSeed(RobotState state, const JointGroup& group, Rng& rng) {
  const auto& limits = state.model().variableLimits();
  Eigen::VectorXd q = state.groupPositions(group);
  for (std::size_t i = 0; i < group.variables.size(); ++i) {
    const VariableLimits& l = limits[static_cast<std::size_t>(group.variables[i])];
    if (std::isfinite(l.lower) && std::isfinite(l.upper))
      q[static_cast<Eigen::Index>(i)] = rng.uniform(l.lower, l.upper);
  }
  state.setGroupPositions(group, q);
  return state;
}

void setArmState(RobotState& robot, const ArmInfo& arm, const std::string& state) {
  for (const auto& [variable, value] : robot.model().groupState(arm.group, state))
    robot.setPosition(variable, value);
}

void addCounts(OperatorResult& to, const OperatorResult& from) {
  to.planner_calls += from.planner_calls;
  to.planner_time_s += from.planner_time_s;
  to.straight_checks += from.straight_checks;
  to.collision_checks += from.collision_checks;
}

}  // namespace refinery::detail
