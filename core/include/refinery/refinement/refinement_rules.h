#pragma once
/// @file
/// Learned rules for randomized refinement, the paper's own next steps (Chitnis et al.
/// 2016, Sec. VII): *when to return to the task planner* instead of Algorithm 1's fixed
/// iteration limit, and *which parameter to resample* after a failure instead of a uniform
/// pick. Both are fitted from refinements run with the fixed rules (learning/rule_fit.h)
/// and switched on in the config (`refinement.return_rule`, `refinement.resample_rule`).
///
/// * Return rule: go back to the task planner once the refinement has made no progress
///   (the furthest step it reached) for `stall_patience` iterations. The patience is the one
///   of the candidates that minimises the expected motion-planner calls per solution
///   (restarts treated as fresh refinements); 0 when the fixed limit was cheapest.
/// * Resample rule: each candidate parameter is picked with probability proportional to
///   how often resampling a parameter of its class resolved the failure in the fitted
///   refinements (the next iteration got past the failing step). A class is the failure's
///   kind, the parameter's type, and whether the failing step introduced the parameter.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "refinery/refinement/refinement_problem.h"
#include "refinery/rng.h"

namespace refinery {

struct RefinementFailure;

/// How often resampling a parameter of one class resolved the failure.
struct ResampleTally {
  std::size_t tries = 0;
  std::size_t resolved = 0;
  /// The resolve rate with a uniform prior (Laplace's rule): 0.5 for an unseen class.
  double rate() const {
    return (static_cast<double>(resolved) + 1.0) / (static_cast<double>(tries) + 2.0);
  }
};

struct RefinementRules {
  /// Iterations without progress before returning to the task planner; 0: never early.
  std::size_t stall_patience = 0;
  /// By resampleClass().
  std::map<std::string, ResampleTally> resample;
  /// What the patience was chosen from: expected MP calls per solution for each patience
  /// tried (0 stands for the fixed limit); a patience that never solved is absent.
  std::map<std::size_t, double> patience_costs;
  int refinements = 0;  ///< refinements the rules were fitted from

  bool empty() const { return refinements == 0; }
  /// For people: "return after 8 stalled iterations: 6.10 MP calls per solution (fixed
  /// limit: 9.75)", then one line per resample class, "motion_failure/base_pose/earlier:
  /// resolved 12 of 40 (0.31)".
  std::vector<std::string> summary() const;
  /// {stall_patience, refinements, patience_costs: {K: calls}, resample: {class: [tries,
  /// resolved]}}.
  YAML::Node toYaml() const;
  /// The inverse of toYaml(); throws ConfigError naming `source` and the key at fault.
  static RefinementRules fromYaml(const YAML::Node& node, const std::string& source);
};

/// "motion_failure/grasp_pose_left/own": the failure's kind, `param`'s type, and `own`
/// when the failing step is the first that uses the parameter, `earlier` when an earlier
/// step uses it, `later` otherwise.
std::string resampleClass(const RefinementProblem& problem, const RefinementFailure& failure,
                          int param);

/// One of `candidates` (not empty), each with probability proportional to its class's
/// rate in `rules`.
int chooseResample(const RefinementRules& rules, const RefinementProblem& problem,
                   const RefinementFailure& failure, const std::vector<int>& candidates, Rng& rng);

}  // namespace refinery
