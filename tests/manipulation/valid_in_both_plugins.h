#pragma once
// A run's final trajectories checked again in both collision plugins, as `refinery run
// --validate-with` checks them (app::validateRun, in refinery_app).
#include <algorithm>
#include <cstddef>
#include <string>

#include <gtest/gtest.h>

#include "refinery/pipeline.h"
#include "run_output.h"

namespace refinery::test {

/// Checks a run's final trajectories again, densely, in a fresh world of each collision
/// plugin (no padding), as `refinery run --validate-with` does. The fewest states either
/// plugin checked.
inline std::size_t expectValidInBothPlugins(Pipeline& session, const DomainProblem& problem,
                                            const RunOutcome& outcome) {
  std::size_t fewest = static_cast<std::size_t>(-1);
  for (const std::string plugin : {"fcl", "bullet"}) {
    const app::RunValidation validation = app::validateRun(session, problem, outcome, plugin);
    EXPECT_TRUE(validation.validated) << plugin << ": " << validation.detail;
    fewest = std::min(fewest, validation.states_checked);
  }
  return fewest;
}

}  // namespace refinery::test
