// RobotState: variable values with lazily recomputed link poses.
#include "refinery/robot_state.h"

#include "refinery/error.h"
#include "refinery/robot_model.h"

namespace refinery {

RobotState::RobotState(std::shared_ptr<const RobotModel> model)
    : model_(std::move(model)), positions_(model_->defaultPositions()) {}

void RobotState::setPositions(const Eigen::VectorXd& q) {
  if (q.size() != model_->variableCount())
    throw ModelError(model_->urdfPath().string() + ": state of robot '" + model_->name() +
                     "' needs " + std::to_string(model_->variableCount()) + " values, got " +
                     std::to_string(q.size()));
  positions_ = q;
  dirty_ = true;
}

void RobotState::setPosition(int variable, double value) {
  positions_[variable] = value;
  dirty_ = true;
}

void RobotState::setPosition(std::string_view variable, double value) {
  const int index = model_->variableIndex(variable);
  if (index < 0)
    throw ModelError(model_->urdfPath().string() + ": robot '" + model_->name() +
                     "' has no variable '" + std::string(variable) + "'");
  setPosition(index, value);
}

Eigen::VectorXd RobotState::groupPositions(const JointGroup& group) const {
  Eigen::VectorXd out(static_cast<Eigen::Index>(group.variables.size()));
  for (std::size_t i = 0; i < group.variables.size(); ++i)
    out[static_cast<Eigen::Index>(i)] = positions_[group.variables[i]];
  return out;
}

void RobotState::setGroupPositions(const JointGroup& group, const Eigen::VectorXd& values) {
  if (values.size() != static_cast<Eigen::Index>(group.variables.size()))
    throw ModelError(model_->urdfPath().string() + ": group '" + group.name + "' has " +
                     std::to_string(group.variables.size()) + " variables, got " +
                     std::to_string(values.size()) + " values");
  for (std::size_t i = 0; i < group.variables.size(); ++i)
    positions_[group.variables[i]] = values[static_cast<Eigen::Index>(i)];
  dirty_ = true;
}

const std::vector<Pose>& RobotState::linkPoses() const {
  if (dirty_) {
    model_->forwardKinematics(positions_, link_poses_);
    dirty_ = false;
  }
  return link_poses_;
}

}  // namespace refinery
