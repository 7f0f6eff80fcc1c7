#pragma once
// Where a run's refinements failed: every motion-planning failure and violated precondition
// of every refinement, counted by the step's name and what failed. A run that stops without
// a solution says, with this, which step held it back (`refinery run` prints the top ones;
// the run JSON has them all), instead of leaving a person to guess from the counters.

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "refinery/refinement/refinement_problem.h"

namespace refinery::app {

class FailureTally final : public RefinementObserver {
 public:
  struct Entry {
    std::string step;    ///< "(move-base bp_start bp_block_c)"
    std::string detail;  ///< what failed, as the domain said it
    std::size_t count = 0;
  };

  void onStart(const RefinementProblem& problem) override { problem_ = &problem; }
  void onStep(std::size_t op, const StepOutcome& outcome) override;

  /// Most frequent first (ties: by step, then detail, so the order is reproducible).
  std::vector<Entry> entries() const;
  std::size_t total() const { return total_; }
  nlohmann::json json() const;

 private:
  const RefinementProblem* problem_ = nullptr;
  std::map<std::pair<std::string, std::string>, std::size_t> counts_;
  std::size_t total_ = 0;
};

/// "  12x (move-base bp_start bp_block_c): goal in collision: ..." for the `limit` most
/// frequent failures.
std::string failureSummary(const FailureTally& tally, std::size_t limit);

}  // namespace refinery::app
