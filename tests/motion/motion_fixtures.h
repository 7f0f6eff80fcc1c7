#pragma once
// Fixtures of the motion-planning tests: a small mobile arm written to a temporary folder,
// the "ompl" planner and collision worlds made through the PluginLoader, and a check of a
// path by dense interpolation in any collision world.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "motion_worlds.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "robot/temp_files.h"

namespace refinery::test {

// A planar base (SRDF virtual joint: x, y, theta) carrying an arm that moves in the
// horizontal plane 0.3 m up: j1 (shoulder, +-3 rad, link 0.6 m), j2 (elbow, +-2.5 rad,
// link 0.4 m) and j3 (a continuous wrist, link 0.15 m). Reach from the shoulder: 1.15 m.
inline const char* kMoverUrdf = R"(<?xml version="1.0"?>
<robot name="mover">
  <link name="base"><collision><origin xyz="0 0 0.1"/><geometry><box size="0.4 0.4 0.2"/></geometry></collision></link>
  <link name="l1"><collision><origin xyz="0.3 0 0"/><geometry><box size="0.6 0.06 0.06"/></geometry></collision></link>
  <link name="l2"><collision><origin xyz="0.2 0 0"/><geometry><box size="0.4 0.05 0.05"/></geometry></collision></link>
  <link name="l3"><collision><origin xyz="0.075 0 0"/><geometry><box size="0.15 0.04 0.04"/></geometry></collision></link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="l1"/><child link="l2"/><origin xyz="0.6 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="1" velocity="1"/>
  </joint>
  <joint name="j3" type="continuous">
    <parent link="l2"/><child link="l3"/><origin xyz="0.4 0 0"/><axis xyz="0 0 1"/>
  </joint>
</robot>
)";

inline const char* kMoverSrdf = R"(<?xml version="1.0"?>
<robot name="mover">
  <virtual_joint name="world_joint" type="planar" parent_frame="world" child_link="base"/>
  <group name="arm"><chain base_link="base" tip_link="l3"/></group>
  <group name="base"><joint name="world_joint"/></group>
</robot>
)";

/// The mover robot, loaded from files in a folder of the running test.
class MoverRobot {
 public:
  MoverRobot() {
    const auto urdf = dir_.write("mover.urdf", kMoverUrdf);
    dir_.write("mover.srdf", kMoverSrdf);
    model_ = RobotModel::load(urdf);
  }
  const std::shared_ptr<const RobotModel>& model() const { return model_; }
  /// Base at (x, y, theta), arm at (j1, j2, j3).
  RobotState state(double x, double y, double theta, double j1, double j2, double j3) const {
    RobotState s(model_);
    s.setGroupPositions(model_->group("base"), Eigen::Vector3d(x, y, theta));
    s.setGroupPositions(model_->group("arm"), Eigen::Vector3d(j1, j2, j3));
    return s;
  }

 private:
  TempDir dir_;
  std::shared_ptr<const RobotModel> model_;
};

/// The largest difference between two group values of the mover's arm or base, with the
/// angles (the arm's continuous j3, the base's theta) compared modulo whole turns.
inline double moverGap(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double gap = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    double d = a[i] - b[i];
    if (i == 2) d = std::remainder(d, 2.0 * 3.14159265358979323846);
    gap = std::max(gap, std::abs(d));
  }
  return gap;
}

/// The first colliding state of `path` (group values; consecutive waypoints joined by
/// straight lines in the values, which is how the planner's unwrapped paths move) checked
/// every `step` (max-norm) in `world`; "" when none collides.
inline std::string firstCollision(CollisionWorld& world, const RobotState& start,
                                  const std::string& group_name,
                                  const std::vector<Eigen::VectorXd>& path, double step) {
  const JointGroup& group = start.model().group(group_name);
  RobotState state = start;
  const auto check = [&](const Eigen::VectorXd& q, const std::string& where) -> std::string {
    state.setGroupPositions(group, q);
    world.setRobotState(state);
    CollisionReport report;
    if (!world.inCollision(&report)) return "";
    std::string text = where + ": ";
    for (const auto& c : report.contacts) text += c.body_a + "/" + c.body_b + " ";
    return text;
  };
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (auto bad = check(path[k], "waypoint " + std::to_string(k)); !bad.empty()) return bad;
    if (k + 1 == path.size()) break;
    const Eigen::VectorXd delta = path[k + 1] - path[k];
    const int steps = std::max(1, static_cast<int>(std::ceil(delta.cwiseAbs().maxCoeff() / step)));
    for (int j = 1; j < steps; ++j) {
      const Eigen::VectorXd q = path[k] + delta * (static_cast<double>(j) / steps);
      if (auto bad = check(q, "segment " + std::to_string(k) + " at " + std::to_string(j) + "/" +
                                  std::to_string(steps));
          !bad.empty())
        return bad;
    }
  }
  return "";
}

}  // namespace refinery::test
