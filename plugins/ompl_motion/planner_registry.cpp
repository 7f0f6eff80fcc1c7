#include "planner_registry.h"

#include <functional>
#include <map>

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>

#include "refinery/error.h"

namespace refinery::detail {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// ompl::RNG::setSeed() is process-global and works only before the first RNG exists, so
// a library cannot use it. Every OMPL RNG can be reseeded locally instead; a planner's
// `rng_` is protected, hence this thin subclass.
template <class P>
class Seeded final : public P {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : P(si) {
    this->rng_.setLocalSeed(seed);
  }
};

// Planners without an RNG member of their own (they draw through state samplers only).
template <class P>
ob::PlannerPtr plain(const ob::SpaceInformationPtr& si, std::uint_fast32_t /*seed*/) {
  return std::make_shared<P>(si);
}
template <class P>
ob::PlannerPtr seeded(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) {
  return std::make_shared<Seeded<P>>(si, seed);
}

using Maker = ob::PlannerPtr (*)(const ob::SpaceInformationPtr&, std::uint_fast32_t);

const std::vector<std::pair<std::string, Maker>>& makers() {
  static const std::vector<std::pair<std::string, Maker>> table = {
      {"RRTConnect", &seeded<og::RRTConnect>},
      {"RRT", &seeded<og::RRT>},
      {"RRTstar", &seeded<og::RRTstar>},
      {"BiTRRT", &plain<og::BiTRRT>},
      {"TRRT", &seeded<og::TRRT>},
      {"LazyRRT", &seeded<og::LazyRRT>},
      {"BiEST", &seeded<og::BiEST>},
      {"EST", &seeded<og::EST>},
      {"PRM", &seeded<og::PRM>},
      {"PRMstar", &seeded<og::PRMstar>},
      {"LazyPRM", &plain<og::LazyPRM>},
      {"LazyPRMstar", &plain<og::LazyPRMstar>},
  };
  return table;
}

}  // namespace

const std::vector<std::string>& supportedPlanners() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : makers()) out.push_back(entry.first);
    return out;
  }();
  return names;
}

const std::vector<std::string>& projectionBasedPlanners() {
  static const std::vector<std::string> names = {"KPIECE1", "BKPIECE1", "LBKPIECE1", "ProjEST",
                                                 "SBL",     "pSBL",     "PDST",      "STRIDE"};
  return names;
}

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si,
                           std::uint_fast32_t seed) {
  for (const auto& entry : makers()) {
    if (entry.first == name) return entry.second(si, seed);
  }
  throw PluginError("ompl: no planner named '" + name + "'");
}

}  // namespace refinery::detail
