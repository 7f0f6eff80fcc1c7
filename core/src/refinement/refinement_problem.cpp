#include "refinery/refinement/refinement_problem.h"

namespace refinery {

RefinementObserver::~RefinementObserver() = default;
RefinementProblem::~RefinementProblem() = default;

void RefinementStats::add(const RefinementStats& other) {
  iterations += other.iterations;
  resamples += other.resamples;
  samples += other.samples;
  ik_calls += other.ik_calls;
  ik_failures += other.ik_failures;
  mp_calls += other.mp_calls;
  mp_time_s += other.mp_time_s;
  mp_failures += other.mp_failures;
  precondition_violations += other.precondition_violations;
  straight_checks += other.straight_checks;
  collision_checks += other.collision_checks;
}

}  // namespace refinery
