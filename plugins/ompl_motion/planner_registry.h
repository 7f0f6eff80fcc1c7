#pragma once
// Builds OMPL geometric planners by name, each with its own seeded random number stream.

#include <cstdint>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

namespace refinery::detail {

/// Planner names the plugin builds (the `planner:` values it accepts).
const std::vector<std::string>& supportedPlanners();

/// OMPL planners that need a projection (the KPIECE family, ProjEST, SBL, PDST, STRIDE):
/// refused, because with Debian's OMPL 1.5.2 and Eigen 3.4 they abort on an Eigen assertion.
const std::vector<std::string>& projectionBasedPlanners();

/// A new planner `name` (one of supportedPlanners()) on `si`. Planners that hold their own
/// ompl::RNG get `seed` as its local seed; the others draw only through state samplers.
ompl::base::PlannerPtr makePlanner(const std::string& name,
                                   const ompl::base::SpaceInformationPtr& si,
                                   std::uint_fast32_t seed);

}  // namespace refinery::detail
