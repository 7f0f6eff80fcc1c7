#pragma once
/// @file
/// Records the parameter values a run drew and why the rejected ones were rejected, for
/// the browser replay (replay_page.h). Passed to Pipeline::run as its observer.
///
/// A value is rejected for "ik" when its IK check fails (onSample reports it at once). A
/// feasible value that is later replaced (the refiner draws or assigns another value for
/// the same parameter) is rejected for the last motion-planning outcome reported since it
/// was drawn: "collision" when the outcome names colliding pairs, else "motion" for a
/// motion-planner failure and "precondition" for a violated precondition; "replaced"
/// when nothing failed in between (backtracking may move on for another parameter's sake).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "refinery/refinement/refinement_problem.h"

namespace refinery::app {

struct RecordedSample {
  std::string name;  ///< the symbol, e.g. "gp_can1_left"
  std::string type;  ///< the parameter type
  std::string role;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< world point the value stands for
  std::string reason;                                  ///< why it was rejected
  int plan = 0;                                        ///< which symbolic plan (0-based)
};

/// Where a parameter value lies in the world, as the run picture draws it: the frame's
/// transform of the value's first three numbers (base poses: x, y on the floor).
Eigen::Vector3d worldPointOf(const PlanParameter& parameter, const Eigen::VectorXd& values);

class SampleRecorder final : public RefinementObserver {
 public:
  void onStart(const RefinementProblem& problem) override;
  void onSample(int param, bool ik_feasible) override;
  void onMotion(std::size_t op, const StepOutcome& outcome) override;

  /// Every rejected value of every refinement, in the order they were rejected.
  const std::vector<RecordedSample>& rejected() const { return rejected_; }

 private:
  void reject(int param, const Eigen::VectorXd& values, const std::string& reason);

  const RefinementProblem* problem_ = nullptr;  ///< valid during one refinement only
  int plan_ = -1;
  /// Per parameter: the last feasible value not yet replaced, and whether there is one.
  std::vector<Eigen::VectorXd> pending_;
  std::vector<bool> has_pending_;
  std::string last_failure_;
  std::vector<RecordedSample> rejected_;
};

}  // namespace refinery::app
