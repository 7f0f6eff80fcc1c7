#pragma once
// The OMPL state space of one joint group, and the conversions between a group's variable
// values (the order of JointGroup::variables) and OMPL states.
//
//   - A planar base (three variables: x, y, theta of a planar joint, or two prismatic joints
//     and one continuous joint) becomes an SE2StateSpace. Its x/y bounds are
//     `base_bounds` when given (cut to the joints' limits), else the joints' limits, else a
//     box `base_margin` around start and goal.
//   - Any other group becomes a RealVectorStateSpace over its variables within their
//     limits, plus one SO2StateSpace per continuous joint (a compound space when both
//     occur). Unbounded prismatic variables get the start/goal box too.
// Angular (SO2) values are wrapped into [-pi, pi) inside OMPL; paths handed back are
// unwrapped so they start exactly at the start values and move continuously.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/StateSpace.h>
#include <Eigen/Core>

#include "ompl_settings.h"
#include "refinery/rng.h"
#include "refinery/robot_model.h"

namespace refinery::detail {

class GroupSpace {
 public:
  /// `sampler_seeds` supplies the local seed of every state sampler OMPL allocates on this
  /// space (in allocation order, which is deterministic for a given planner).
  GroupSpace(const RobotModel& model, const JointGroup& group, const Eigen::VectorXd& start,
             const Eigen::VectorXd& goal, const OmplSettings& settings,
             std::shared_ptr<Rng> sampler_seeds);

  const ompl::base::StateSpacePtr& space() const { return space_; }
  bool isPlanarBase() const { return planar_base_; }
  /// e.g. "SE2(x=base/x, y=base/y, theta=base/theta)" or "R^7", "R^5 x SO2^2".
  const std::string& description() const { return description_; }
  std::size_t dimension() const { return names_.size(); }

  /// Group values -> OMPL state (angles wrapped).
  void toState(const Eigen::VectorXd& values, ompl::base::State* state) const;
  /// OMPL state -> group values (angles in [-pi, pi)).
  void fromState(const ompl::base::State* state, Eigen::VectorXd& values) const;

  /// The Euclidean length of the motion from a to b over the group's variables, angles the
  /// short way round: radians for revolute and continuous joints (a base's heading too),
  /// metres for prismatic ones (a base's x and y). Motions are checked at steps of this length.
  double stepDistance(const ompl::base::State* a, const ompl::base::State* b) const;

  /// "" when the values lie inside the space's bounds, else which variable is outside which
  /// interval.
  std::string outOfBounds(const Eigen::VectorXd& values) const;

  /// Waypoints as group values: the first is `start` exactly, angles continue from it
  /// (each step takes the short way round, as OMPL's SO2 interpolation does).
  std::vector<Eigen::VectorXd> unwrap(const std::vector<Eigen::VectorXd>& wrapped,
                                      const Eigen::VectorXd& start) const;

 private:
  ompl::base::StateSpacePtr space_;
  bool planar_base_ = false;
  bool real_vector_ = false;  ///< space_ is one RealVectorStateSpace (no angles, no base)
  std::string description_;
  std::vector<std::string> names_;     // per group variable
  std::vector<bool> angular_;          // per group variable: an SO2 component
  std::vector<double> lower_, upper_;  // per group variable (unused for angular ones)
  std::vector<int> real_to_group_;     // OMPL's real-value order -> group variable
};

}  // namespace refinery::detail
