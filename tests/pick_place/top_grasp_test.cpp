// Top grasps: the Panda takes can1 from among four posts (tests/pick_place/data/
// panda_boxed_in.yaml), which no side grasp passes, straight from above, and sets it down
// upright in the target square; with `grasps: [side]` the same problem has no refinement.
#include <gtest/gtest.h>

#include "manipulation/pick_place_fixture.h"
#include "refinery/run_config.h"

namespace refinery {
namespace {

// A run with what its outcome refers to (the problem's scene, the plugins' code) alive.
struct PandaRun {
  explicit PandaRun(const RunConfig& config)
      : loader(test::buildTreePlugins()),
        session(config, loader),
        problem(session.problem(1)),
        outcome(session.run(*problem, 1, Deadline::never())) {}
  PluginLoader loader;
  Pipeline session;
  std::unique_ptr<DomainProblem> problem;
  RunOutcome outcome;
};

TEST(TopGrasps, AHandFromAboveTakesACanFromAmongPostsAndSetsItDownUpright) {
  const auto file = test::sourceDir() / "tests/pick_place/data/run_panda_top_grasp.yaml";
  const RunConfig config = RunConfig::load(file);
  const PandaRun run(config);
  const RunOutcome& outcome = run.outcome;
  ASSERT_TRUE(outcome.solved) << outcome.status << ": " << outcome.message;
  bool top = false;
  for (const auto& p : outcome.parameters) {
    if (p.type != "grasp_pose_arm") continue;
    top = p.value.values.head<2>().norm() < 0.03 && p.value.values.z() > 0.06;
  }
  EXPECT_TRUE(top) << "the grasp is straight above the can";
  ASSERT_NE(outcome.final_state, nullptr);
  const Pose can = outcome.final_state->scene.pose("can1");
  EXPECT_GT(can.linear().col(2).z(), 1.0 - 1e-6) << "can1 stands upright";
  EXPECT_NEAR(can.translation().x(), 0.5, 0.07);
  EXPECT_NEAR(can.translation().y(), -0.25, 0.07);

  RunConfig side_only = config;
  side_only.domain.settings = YAML::Clone(config.domain.settings);
  side_only.domain.settings["grasps"] = std::vector<std::string>{"side"};
  EXPECT_FALSE(PandaRun(side_only).outcome.solved);
}

}  // namespace
}  // namespace refinery
