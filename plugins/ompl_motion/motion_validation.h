#pragma once
// How the "ompl" plugin checks motions: a motion validator whose step is a plain Euclidean
// length over the group's variables (GroupSpace::stepDistance), and the dense re-validation
// of a final path with that same step.
//
// Why not OMPL's DiscreteMotionValidator: it steps every component of a compound space at
// one fraction of that component's own extent, so on pr2_lite's arm (R^5 x SO2^2) the two
// continuous wrist joints were checked every 4.8 mrad and the other joints every 10.3 mrad
// for a `resolution` of 0.02, and the SE2 base turned in steps of 2 mrad. The step here is
// the same bound on every variable, and it can be changed between the search (coarse,
// `search_resolution`) and the final re-validation (fine, `resolution`).
//
// The states of one motion go to the collision world together, as the columns of one
// matrix (CollisionWorld::firstCollidingState), in the order a one-at-a-time check would
// visit them: a world that checks many states at once (SIMD) gets them all, any other
// checks them in that order and stops at the first collision, as before.

#include <functional>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <Eigen/Core>

#include "group_space.h"

namespace refinery::detail {

/// Group states as the columns of a matrix -> the index of the first in collision, or -1.
using FirstInvalidState = std::function<long(const Eigen::MatrixXd& states)>;

class StepMotionValidator final : public ompl::base::MotionValidator {
 public:
  StepMotionValidator(const ompl::base::SpaceInformationPtr& si, const GroupSpace& space,
                      double step, FirstInvalidState first_invalid);
  ~StepMotionValidator() override;
  StepMotionValidator(const StepMotionValidator&) = delete;
  StepMotionValidator& operator=(const StepMotionValidator&) = delete;

  /// The longest step between checked states from now on.
  void setStep(double step) { step_ = step; }
  double step() const { return step_; }

  /// Segments of at most `step` on the motion from a to b (at least 1).
  unsigned int segments(const ompl::base::State* a, const ompl::base::State* b, double step) const;

  /// Like OMPL's DiscreteMotionValidator: the end state first, then the interior in
  /// bisection order, which finds an obstacle in the middle of a motion in few checks.
  /// Neither checks s1 (the planner has).
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// In order from s1; `lastValid` gets the last valid state and its fraction of the motion.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

  /// The states to check on the motion from a to b, in order: b itself first when
  /// `end_first`, then those at each of `fractions` (interpolated; with `enforce_bounds`,
  /// brought back within the space's bounds, as an angle a hair past pi).
  struct Probes {
    bool end_first = false;
    std::vector<double> fractions;
    bool enforce_bounds = false;
  };
  /// The index of the first probe in collision, or -1.
  long firstInvalid(const ompl::base::State* a, const ompl::base::State* b,
                    const Probes& probes) const;

 private:
  /// Counts one checked motion as valid or invalid (OMPL's getValidMotionCount and
  /// getInvalidMotionCount), returning `ok`.
  bool counted(bool ok) const;

  const GroupSpace& space_;
  double step_;
  FirstInvalidState first_invalid_;
  // Scratch of firstInvalid (OMPL calls checkMotion const; one planner thread at a time).
  mutable Eigen::MatrixXd columns_;
  mutable Eigen::VectorXd values_;
  mutable Probes probes_;
  ompl::base::State* probe_;
};

/// Checks every state of `path` at steps of at most `step`: each waypoint within bounds and
/// valid, and the interior states of each segment. Returns the index of the first segment
/// with a colliding or out-of-bounds state, or -1 when the path is valid.
long firstInvalidSegment(const ompl::base::SpaceInformationPtr& si,
                         const StepMotionValidator& validator,
                         const ompl::geometric::PathGeometric& path, double step);

/// The path with the states a check at `step` visits, at most `max_waypoints` in all (spread
/// evenly along the path when the cap bites).
void densifyPath(const StepMotionValidator& validator, ompl::geometric::PathGeometric& path,
                 double step, int max_waypoints);

}  // namespace refinery::detail
