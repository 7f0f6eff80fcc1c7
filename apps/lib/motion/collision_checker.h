#pragma once
// A robot in a scene, asked about one joint group's values: whether they collide, how far
// the robot is from the scene, what touches. Python's refinery.CollisionChecker; the world
// is a collision plugin's (bullet, fcl, a third party's), filled from a Refinery scene or
// a MoveIt PlanningScene as `refinery motion` fills it.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "motion/motion_query.h"
#include "refinery/collision_world.h"
#include "refinery/plugin_loader.h"

namespace refinery::app {

class CollisionChecker {
 public:
  /// `query`'s robot, srdf, scene, group and collision plugin are used (its request, when
  /// set, only for the group name and the other joints' values). Throws ConfigError and
  /// PluginError as `refinery motion` does.
  explicit CollisionChecker(const MotionQuery& query);

  const std::vector<std::string>& variables() const { return variables_; }

  /// Whether the robot with the group at `q` collides (with itself or the scene).
  bool inCollision(const Eigen::VectorXd& q);
  /// The colliding pairs at `q`, each (a, b) with a < b.
  std::vector<std::pair<std::string, std::string>> contacts(const Eigen::VectorXd& q);
  /// The least distance between a robot link and a scene body at `q` (negative: they
  /// overlap, about by that much); +infinity for a scene without bodies.
  double distance(const Eigen::VectorXd& q);

 private:
  void place(const Eigen::VectorXd& q);

  PluginLoader loader_;
  ResolvedQuery resolved_;
  const JointGroup* group_ = nullptr;
  PluginPtr<CollisionWorld> world_;
  RobotState state_;
  std::vector<std::string> variables_;
  std::vector<std::string> links_;   ///< robot links with collision geometry
  std::vector<std::string> bodies_;  ///< the scene's bodies
};

}  // namespace refinery::app
