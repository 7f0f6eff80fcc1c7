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

#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "group_space.h"

namespace refinery::detail {

class StepMotionValidator final : public ompl::base::MotionValidator {
 public:
  StepMotionValidator(const ompl::base::SpaceInformationPtr& si, const GroupSpace& space,
                      double step);

  /// The longest step between checked states from now on.
  void setStep(double step) { step_ = step; }
  double step() const { return step_; }

  /// Segments of at most `step` on the motion from a to b (at least 1).
  unsigned int segments(const ompl::base::State* a, const ompl::base::State* b, double step) const;

  /// Like OMPL's DiscreteMotionValidator: the end state first, then the interior in
  /// bisection order, which finds an obstacle in the middle of a motion in few checks.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// In order from s1; `lastValid` gets the last valid state and its fraction of the motion.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

 private:
  /// Counts one checked motion as valid or invalid (OMPL's getValidMotionCount and
  /// getInvalidMotionCount), returning `ok`.
  bool counted(bool ok) const;

  const GroupSpace& space_;
  double step_;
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
