// The "ompl" motion planner's strict settings: refused planners, keys and values, each
// named with where it was written; planner parameters checked against the planner.
#include <gtest/gtest.h>

#include <string>

#include "motion_fixtures.h"
#include "refinery/error.h"

namespace refinery::test {
namespace {

// The ConfigError the settings raise, or "" when they are accepted.
std::string configError(const std::string& yaml) {
  try {
    makeOmpl(yaml, 1, "run.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(OmplSettings, ProjectionBasedPlannersAreRefusedWithTheSupportedList) {
  for (const char* name :
       {"KPIECE1", "BKPIECE1", "LBKPIECE1", "ProjEST", "SBL", "PDST", "STRIDE"}) {
    const std::string message = configError(std::string("{planner: ") + name + "}");
    EXPECT_NE(message.find(std::string("'") + name + "'"), std::string::npos) << message;
    EXPECT_NE(message.find("projection"), std::string::npos) << message;
    EXPECT_NE(message.find("plugins.motion_planner.planner"), std::string::npos) << message;
    EXPECT_NE(message.find("RRTConnect, RRT, RRTstar"), std::string::npos) << message;
  }
  const std::string unknown = configError("{planner: RRTConect}");
  EXPECT_NE(unknown.find("unknown planner 'RRTConect'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("LazyPRM"), std::string::npos) << unknown;
}

TEST(OmplSettings, UnknownKeysAreRefusedByName) {
  const std::string message = configError("{planner: RRT,\n time_limt: 0.5}");
  EXPECT_NE(message.find("run.yaml:2:2"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown key 'time_limt'"), std::string::npos) << message;
  EXPECT_NE(message.find("time_limit"), std::string::npos) << message;
}

TEST(OmplSettings, BadValuesAreRefusedNamingTheKey) {
  EXPECT_NE(configError("{time_limit: -1}").find("time_limit"), std::string::npos);
  EXPECT_NE(configError("{resolution: 0}").find("resolution"), std::string::npos);
  EXPECT_NE(configError("{search_resolution: -0.1}").find("search_resolution"), std::string::npos);
  EXPECT_NE(configError("{base_resolution: 0}").find("base_resolution"), std::string::npos);
  EXPECT_NE(configError("{base_shortcuts: 3}").find("base_shortcuts"), std::string::npos);
  EXPECT_NE(configError("{simplify_time: -0.5}").find("simplify_time"), std::string::npos);
  EXPECT_NE(configError("{simplify: maybe}").find("simplify"), std::string::npos);
  EXPECT_NE(configError("{max_waypoints: 1}").find("max_waypoints"), std::string::npos);
  EXPECT_NE(configError("{base_bounds: [1, 0, 0, 1]}").find("base_bounds"), std::string::npos);
  EXPECT_NE(configError("{base_bounds: [0, 1, 0]}").find("base_bounds"), std::string::npos);
  EXPECT_NE(configError("{log_level: loud}").find("log_level"), std::string::npos);
  EXPECT_NE(configError("{seed: -3}").find("seed"), std::string::npos);
  EXPECT_NE(configError("{max_checks: -1}").find("max_checks"), std::string::npos);
  EXPECT_NE(configError("{max_checks: 0.5}").find("max_checks"), std::string::npos);
  EXPECT_EQ(configError("{planner: RRTConnect, time_limit: 0.5, resolution: 0.01, simplify: false,"
                        " simplify_time: 0.2, smooth: true, direct_first: false, interpolate: "
                        "true, max_waypoints: 50,"
                        " base_bounds: [-1, 1, -2, 2], base_margin: 0.5, seed: 4, log_level: error,"
                        " max_checks: 20000, search_resolution: 0.05, base_resolution: 0.008,"
                        " base_shortcuts: false,"
                        " planner_params: {range: 0.3}}"),
            "");
}

TEST(OmplSettings, PlannerParametersAreCheckedAgainstThePlanner) {
  const std::string message = configError("{planner: RRTConnect, planner_params: {rnage: 0.3}}");
  EXPECT_NE(message.find("'rnage'"), std::string::npos) << message;
  EXPECT_NE(message.find("range"), std::string::npos) << message;
  EXPECT_NE(message.find("plugins.motion_planner.planner_params.rnage"), std::string::npos)
      << message;
  EXPECT_NE(configError("{planner: RRT, planner_params: {goal_bias: lots}}").find("goal_bias"),
            std::string::npos);
}

}  // namespace
}  // namespace refinery::test
