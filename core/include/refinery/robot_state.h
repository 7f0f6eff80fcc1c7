#pragma once
/// @file
/// RobotState: the mutable values of a RobotModel's variables, with cached link poses.
/// Not thread-safe (the cache is filled lazily); give each thread its own copy.

#include <memory>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "refinery/geometry.h"

namespace refinery {

class RobotModel;
struct JointGroup;

class RobotState {
 public:
  /// Starts at the model's default positions.
  explicit RobotState(std::shared_ptr<const RobotModel> model);

  const RobotModel& model() const { return *model_; }
  const std::shared_ptr<const RobotModel>& modelPtr() const { return model_; }

  const Eigen::VectorXd& positions() const { return positions_; }
  void setPositions(const Eigen::VectorXd& q);
  double position(int variable) const { return positions_[variable]; }
  void setPosition(int variable, double value);
  /// By variable name; throws ModelError when there is no such variable.
  void setPosition(std::string_view variable, double value);

  Eigen::VectorXd groupPositions(const JointGroup& group) const;
  void setGroupPositions(const JointGroup& group, const Eigen::VectorXd& values);

  /// World pose of every link, recomputed only after a change.
  const std::vector<Pose>& linkPoses() const;
  const Pose& linkPose(int link) const { return linkPoses()[static_cast<std::size_t>(link)]; }

 private:
  std::shared_ptr<const RobotModel> model_;
  Eigen::VectorXd positions_;
  mutable std::vector<Pose> link_poses_;
  mutable bool dirty_ = true;
};

}  // namespace refinery
