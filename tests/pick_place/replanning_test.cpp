// Replanning that moves an obstruction: the Pipeline on examples/pick_place/blocked_can.yaml
// (can1 reachable only past can2, fixed posts at its sides) learns that can2 obstructs
// the grasp, plans to move it to the stash square first, and its final motion is
// collision-free in both collision plugins.
#include <gtest/gtest.h>

#include <algorithm>

#include "manipulation/pick_place_fixture.h"
#include "manipulation/valid_in_both_plugins.h"
#include "manipulation/validation.h"
#include "refinery/run_config.h"

namespace refinery {
namespace {

int find(const std::vector<PlanStep>& plan, const std::string& action, const std::string& object) {
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (plan[i].action == action && plan[i].arguments.size() > 1 && plan[i].arguments[1] == object)
      return static_cast<int>(i);
  }
  return -1;
}

class BlockedCan : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(BlockedCan, ReplanningMovesTheObstructionFirst) {
  const std::uint64_t seed = GetParam();
  const RunConfig config =
      RunConfig::load(test::sourceDir() / "examples/pick_place/blocked_can.yaml");
  PluginLoader loader(test::buildTreePlugins());
  Pipeline session(config, loader);
  const std::unique_ptr<DomainProblem> problem = session.problem(seed);
  // No deadline of the test's own: the config's refinement.time_limit bounds the run, and a
  // tighter one made the result depend on the machine's load (72 s under ASan on a busy box).
  const RunOutcome outcome = session.run(*problem, seed, Deadline::never());
  ASSERT_TRUE(outcome.solved) << outcome.status << ": " << outcome.message;
  EXPECT_EQ(outcome.status, RunStatus::Solved);
  EXPECT_GE(outcome.task_plans, 2);  // the first plan grasps can1 straight away and fails

  EXPECT_NE(
      std::find(outcome.facts.begin(), outcome.facts.end(), "(obstructs can2 gp_can1_left can1)"),
      outcome.facts.end());
  for (const auto& fact : outcome.facts) {
    // Only can2 can be blamed: the posts and the table are not movable. (Where it was in
    // the way standing in a location, the stash after it was moved, the fact that says so
    // names it too.)
    EXPECT_TRUE(fact.rfind("(obstructs can2 ", 0) == 0 ||
                fact.rfind("(obstructs-from can2 stash1 ", 0) == 0)
        << fact;
  }

  const auto& plan = outcome.plan;
  const int grasp2 = find(plan, "grasp", "can2");
  const int put2 = find(plan, "putdown", "can2");
  const int grasp1 = find(plan, "grasp", "can1");
  const int put1 = find(plan, "putdown", "can1");
  ASSERT_GE(grasp2, 0);
  ASSERT_GT(put2, grasp2);
  ASSERT_GT(grasp1, put2);
  ASSERT_GT(put1, grasp1);
  EXPECT_EQ(plan[put2].arguments[3], "stash1");
  EXPECT_EQ(plan[put1].arguments[3], "target");

  // Where things ended: can1 in the target, can2 in the stash, nothing held.
  ASSERT_NE(outcome.final_state, nullptr);
  for (const auto& [object, region] :
       {std::pair<std::string, std::string>{"can1", "target"}, {"can2", "stash1"}}) {
    EXPECT_EQ(outcome.final_state->scene.attachment(object), nullptr) << object;
    const Eigen::Vector3d bottom =
        outcome.final_state->scene.pose(object).translation() -
        Eigen::Vector3d(0, 0, problem->scene()->body(object).bottom_offset);
    EXPECT_TRUE(problem->scene()->region(region).contains(bottom))
        << object << " at " << bottom.transpose();
  }

  // Four operators, three pieces each.
  EXPECT_EQ(outcome.trajectories.size(), 3 * plan.size());
  EXPECT_GT(test::expectValidInBothPlugins(session, *problem, outcome), 100u);
}

// Seeds 2, 7, 8 and 10 once failed validation in fcl: the carried can skimmed a post by
// under 0.1 mm because padding did not cover held objects. The plugins now pad them.
INSTANTIATE_TEST_SUITE_P(Seeds, BlockedCan, ::testing::Values(1u, 2u, 3u, 4u, 7u, 8u, 10u));

TEST(PickPlaceValidation, FindsACollisionThatWasNotPlannedAround) {
  // The same run's trajectories, replayed in a world where can2 never moved and an extra
  // obstacle sits in the way, are not collision-free: the check can fail.
  const RunConfig config =
      RunConfig::load(test::sourceDir() / "examples/pick_place/blocked_can.yaml");
  PluginLoader loader(test::buildTreePlugins());
  Pipeline session(config, loader);
  const std::unique_ptr<DomainProblem> problem = session.problem(1);
  const RunOutcome outcome = session.run(*problem, 1, Deadline::never());
  ASSERT_TRUE(outcome.solved) << outcome.message;
  // Drop the pieces that move can2 away: can1's grasp then runs into it.
  std::vector<Trajectory> skipped;
  for (const auto& t : outcome.trajectories) {
    if (t.action.find("can2") == std::string::npos) skipped.push_back(t);
  }
  for (auto& t : skipped) {
    auto start = std::make_shared<GeometricState>(*t.start);
    if (start->scene.attachment("can2") == nullptr)
      start->scene.setPose("can2", problem->scene()->body("can2").pose);
    t.start = start;
  }
  YAML::Node settings(YAML::NodeType::Map);
  settings["plugin"] = "fcl";
  auto world = session.makeWorld("fcl", settings);
  populateCollisionWorld(outcome.initial_state->scene, *world);
  const TrajectoryValidation validation = session.domain().validate(*problem, skipped, *world);
  EXPECT_FALSE(validation.valid);
  EXPECT_NE(validation.first_failure.find("can2"), std::string::npos) << validation.first_failure;
  // With how deep, in mm: a graze between two backends' geometry reads differently.
  EXPECT_NE(validation.first_failure.find(" mm deep)"), std::string::npos)
      << validation.first_failure;
}

}  // namespace
}  // namespace refinery
