#include "motion/collision_checker.h"

#include <limits>

#include "refinery/error.h"
#include "refinery/scene.h"

namespace refinery::app {

CollisionChecker::CollisionChecker(const MotionQuery& query)
    : loader_(PluginLoader::Options{}),
      resolved_(resolveQuery(query, nullptr, /*goal_required=*/false)),
      state_(resolved_.start) {
  group_ = &resolved_.robot->group(resolved_.group);
  for (int v : group_->variables)
    variables_.push_back(resolved_.robot->variableNames()[static_cast<std::size_t>(v)]);
  for (const RobotLink& link : resolved_.robot->links())
    if (!link.collision.empty()) links_.push_back(link.name);
  for (const SceneBody& body : resolved_.scene->bodies()) bodies_.push_back(body.name);
  YAML::Node settings = query.collision.settings.IsDefined() && !query.collision.settings.IsNull()
                            ? YAML::Clone(query.collision.settings)
                            : YAML::Node(YAML::NodeType::Map);
  settings["plugin"] = query.collision.plugin;
  PluginContext context;
  context.robot = resolved_.robot;
  context.seed = query.seed;
  context.key_path = query.collision.key_path;
  world_ = loader_.create<CollisionWorld>(query.collision.plugin, settings, context);
  world_->setRobotState(state_);
  populateCollisionWorld(SceneState(resolved_.scene), *world_);
}

void CollisionChecker::place(const Eigen::VectorXd& q) {
  if (q.size() != static_cast<Eigen::Index>(variables_.size())) {
    throw ConfigError(std::to_string(q.size()) + " values for group '" + group_->name +
                      "', which has " + std::to_string(variables_.size()));
  }
  state_.setGroupPositions(*group_, q);
  world_->setRobotState(state_);
}

bool CollisionChecker::inCollision(const Eigen::VectorXd& q) {
  place(q);
  return world_->inCollision();
}

std::vector<std::pair<std::string, std::string>> CollisionChecker::contacts(
    const Eigen::VectorXd& q) {
  place(q);
  CollisionReport report;
  world_->inCollision(&report);
  std::vector<std::pair<std::string, std::string>> out;
  for (const Contact& c : report.contacts) out.emplace_back(c.body_a, c.body_b);
  return out;
}

double CollisionChecker::distance(const Eigen::VectorXd& q) {
  place(q);
  double least = std::numeric_limits<double>::infinity();
  for (const auto& link : links_)
    for (const auto& body : bodies_) least = std::min(least, world_->distance(link, body));
  return least;
}

}  // namespace refinery::app
