#include "motion/collision_checker.h"

#include <limits>

namespace refinery::app {

CollisionChecker::CollisionChecker(const MotionQuery& query)
    : loader_(PluginLoader::Options{}),
      resolved_(resolveQuery(query, nullptr, /*goal_required=*/false)),
      state_(resolved_.start) {
  group_ = &resolved_.robot->group(resolved_.group);
  variables_ = groupVariables(resolved_);
  for (const RobotLink& link : resolved_.robot->links())
    if (!link.collision.empty()) links_.push_back(link.name);
  for (const SceneBody& body : resolved_.scene->bodies()) bodies_.push_back(body.name);
  world_ = makeQueryWorld(query.collision, resolved_, query.seed, loader_);
}

void CollisionChecker::place(const Eigen::VectorXd& q) {
  checkGroupSize(q, *group_, "q");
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
