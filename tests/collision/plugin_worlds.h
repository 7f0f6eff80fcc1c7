#pragma once
// Collision worlds made through the PluginLoader, as a run makes them, and random robot
// states, for the tests of tests/collision and the collision benchmarks.

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "refinery/collision_world.h"
#include "refinery/plugin_context.h"
#include "refinery/plugin_loader.h"
#include "refinery/rng.h"
#include "refinery/robot_model.h"

namespace refinery::test {

/// A world of plugin `plugin` ("bullet", "fcl") with settings `yaml` (a mapping).
inline std::shared_ptr<CollisionWorld> makePluginWorld(const std::string& plugin,
                                                       std::shared_ptr<const RobotModel> robot,
                                                       const std::string& yaml = "{}") {
  PluginLoader loader;
  PluginContext context;
  context.robot = std::move(robot);
  context.key_path = "plugins.collision_world";
  YAML::Node config = YAML::Load(yaml);
  config["plugin"] = plugin;
  return std::shared_ptr<CollisionWorld>(loader.create<CollisionWorld>(plugin, config, context));
}

/// Where random base poses are drawn from: a box of x, y (and any theta).
struct BaseBox {
  Eigen::Vector2d lower = Eigen::Vector2d(-0.2, -0.8);
  Eigen::Vector2d upper = Eigen::Vector2d(0.6, 0.8);
};

/// Every variable uniform in its limits (continuous joints in [-pi, pi]); a planar base
/// uniform in `base` and any heading.
inline Eigen::VectorXd randomPositions(const RobotModel& model, Rng& rng, const BaseBox& box = {}) {
  Eigen::VectorXd q(model.variableCount());
  const auto& limits = model.variableLimits();
  for (int i = 0; i < model.variableCount(); ++i) {
    const auto& l = limits[static_cast<std::size_t>(i)];
    q[i] = std::isfinite(l.lower) && std::isfinite(l.upper) ? rng.uniform(l.lower, l.upper) : 0.0;
  }
  std::vector<int> base;
  for (const RobotJoint& joint : model.joints())
    if (joint.type == JointType::Planar && joint.first_variable >= 0)
      base = {joint.first_variable, joint.first_variable + 1, joint.first_variable + 2};
  if (base.empty() && model.hasGroup("base") && model.group("base").variables.size() == 3)
    base = model.group("base").variables;
  if (!base.empty()) {
    q[base[0]] = rng.uniform(box.lower.x(), box.upper.x());
    q[base[1]] = rng.uniform(box.lower.y(), box.upper.y());
    q[base[2]] = rng.uniform(-M_PI, M_PI);
  }
  return q;
}

}  // namespace refinery::test
