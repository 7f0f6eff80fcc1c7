// The stack domain (plugins/stack): generated towers, the PDDL of stack.pddl with (on ...)
// goals, scene files with a `tower:`, and a tower built by the Pipeline through the plugin.
#include <gtest/gtest.h>

#include "manipulation/pick_place_fixture.h"
#include "manipulation/scenarios.h"
#include "refinery/error.h"
#include "refinery/pddl/task.h"
#include "refinery/pddl/validator.h"
#include "refinery/pipeline.h"
#include "refinery/run_config.h"
#include "stack/stack_problem.h"

namespace refinery {
namespace {

TEST(TowerGenerator, IsDeterministicAndKeepsTheBlocksApart) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const StackProblem a = generateTower(3, seed);
    const StackProblem b = generateTower(3, seed);
    const auto names = a.base.scene->bodyNames(BodyKind::Movable);
    ASSERT_EQ(names.size(), 3u);
    for (const auto& name : names) {
      EXPECT_TRUE(a.base.scene->body(name).pose.isApprox(b.base.scene->body(name).pose)) << name;
      for (const auto& other : names) {
        if (other == name) continue;
        const Eigen::Vector3d d = a.base.scene->body(name).pose.translation() -
                                  a.base.scene->body(other).pose.translation();
        EXPECT_GE(d.head<2>().norm(), 0.18 - 1e-9) << seed << " " << name << " " << other;
      }
    }
    ASSERT_EQ(a.on.size(), 2u);
    EXPECT_EQ(a.on[0], (std::pair<std::string, std::string>{"block1", "block2"}));
    EXPECT_EQ(a.on[1], (std::pair<std::string, std::string>{"block2", "block3"}));
    EXPECT_EQ(a.base.goal_bodies.size(), 3u);
  }
}

TEST(StackPddl, TheTowerIsPlannedAsTwoStacksAndTheValidatorAgrees) {
  const auto robot = RobotModel::load(test::pr2LiteUrdf());
  const auto arms = findArms(*robot);
  const StackProblem problem = generateTower(3, 4);
  const pddl::Task task(
      pddl::Task::parseDomain(test::readTextFile(test::sourceDir() / "plugins/stack/stack.pddl"),
                              "stack.pddl"),
      stackPddlProblem(problem, arms));
  const std::string text = task.problemText();
  EXPECT_NE(text.find("(:goal (and (on block1 block2) (on block2 block3)))"), std::string::npos)
      << text;
  // The goal agenda builds the tower bottom up (the ff planner reaches it stage by stage).
  const auto& agenda = task.problem().goal_agenda;
  ASSERT_EQ(agenda.size(), 2u);
  ASSERT_EQ(agenda[0].size(), 1u);
  EXPECT_EQ(agenda[0][0].str(), "(on block2 block3)");
  ASSERT_EQ(agenda[1].size(), 1u);
  EXPECT_EQ(agenda[1][0].str(), "(on block1 block2)");
  EXPECT_NE(text.find("(clear block3)"), std::string::npos) << text;
  PluginLoader loader(test::buildTreePlugins());
  const auto ff = test::makePlugin<TaskPlanner>(loader, "ff", "{}", robot, "plugins.task_planner");
  const TaskPlanResult plan = ff->plan(task, Deadline::in(10.0));
  ASSERT_TRUE(plan.solved()) << plan.message;
  EXPECT_TRUE(pddl::validatePlan(task, plan.plan).valid);
  int stacks = 0;
  for (const auto& step : plan.plan) stacks += step.action == "stack" ? 1 : 0;
  EXPECT_EQ(stacks, 2);
  // block2 goes onto block3 before block1 goes onto block2.
  int first = -1;
  int second = -1;
  for (std::size_t i = 0; i < plan.plan.size(); ++i) {
    if (plan.plan[i].action != "stack") continue;
    if (plan.plan[i].arguments[1] == "block2") first = static_cast<int>(i);
    if (plan.plan[i].arguments[1] == "block1") second = static_cast<int>(i);
  }
  EXPECT_GE(first, 0);
  EXPECT_GT(second, first);
}

TEST(StackProblemFromConfig, SceneFilesNameTheirTowerAndBadOnesAreLocated) {
  const std::string scenes = (test::sourceDir() / "examples/scenes").string();
  auto load = [&](const std::string& yaml) {
    return stackProblemFromConfig(YAML::Load(yaml), "run.yaml", scenes, 1);
  };
  const StackProblem problem = load("{scene: three_blocks.yaml, tower: [red, green, blue]}");
  ASSERT_EQ(problem.on.size(), 2u);
  EXPECT_EQ(problem.on[0].first, "red");
  EXPECT_EQ(problem.base.stash_regions, std::vector<std::string>{"spare1"});
  auto message = [&](const std::string& yaml) { return test::configErrorOf([&] { load(yaml); }); };
  EXPECT_NE(message("{scene: three_blocks.yaml, tower: [red]}").find("at least two"),
            std::string::npos);
  EXPECT_NE(message("{scene: three_blocks.yaml, tower: [red, table]}").find("'table'"),
            std::string::npos);
  EXPECT_NE(message("{scene: three_blocks.yaml, tower: [red, red]}").find("twice"),
            std::string::npos);
  EXPECT_NE(message("{scenario: tower, blocks: 9}").find("problem.blocks"), std::string::npos);
  EXPECT_NE(message("{scenario: pyramid}").find("pyramid"), std::string::npos);
}

TEST(StackPddl, TheAgendaBuildsBottomUpFromTheRegionButNotIntoTheSussmanAnomaly) {
  const auto robot = RobotModel::load(test::pr2LiteUrdf());
  const auto arms = findArms(*robot);
  const std::string scenes = (test::sourceDir() / "examples/tamp/scenes").string();
  auto agendaOf = [&](const std::string& yaml) {
    return stackPddlProblem(stackProblemFromConfig(YAML::Load(yaml), "run.yaml", scenes, 1), arms)
        .goal_agenda;
  };
  // Hanoi: the bottom disc onto the last peg first, then the tower on it.
  const auto hanoi = agendaOf("{scene: hanoi_3.yaml, tower: [d1, d2, d3], region: peg3}");
  ASSERT_EQ(hanoi.size(), 3u);
  EXPECT_EQ(hanoi[0].at(0).str(), "(at d3 peg3)");
  EXPECT_EQ(hanoi[1].at(0).str(), "(on d2 d3)");
  EXPECT_EQ(hanoi[2].at(0).str(), "(on d1 d2)");
  // C starts on A, and the goal puts A above C: C must move before anything goes onto it.
  EXPECT_TRUE(agendaOf("{scene: sussman.yaml, tower: [A, B, C]}").empty());
  // The same cubes with the goal C on B on A: bottom up is right.
  EXPECT_EQ(agendaOf("{scene: sussman.yaml, tower: [C, B, A]}").size(), 2u);
}

TEST(StackDomain, ThePipelineBuildsTheTowerOfTheExampleScene) {
  RunConfig config = RunConfig::load(test::sourceDir() / "examples/stack/three_blocks.yaml");
  PluginLoader loader(test::buildTreePlugins());
  Pipeline pipeline(config, loader);
  const std::unique_ptr<DomainProblem> problem = pipeline.problem(1);
  const RunOutcome outcome = pipeline.run(*problem, 1, Deadline::in(60.0));
  ASSERT_TRUE(outcome.solved) << outcome.message;
  ASSERT_NE(outcome.final_state, nullptr);
  const SceneState& end = outcome.final_state->scene;
  const Scene& scene = *problem->scene();
  // red stands on green, green on blue: each centred over the one below, touching it.
  for (const auto& [top, below] :
       {std::pair<std::string, std::string>{"red", "green"}, {"green", "blue"}}) {
    const Eigen::Vector3d t = end.pose(top).translation();
    const Eigen::Vector3d b = end.pose(below).translation();
    EXPECT_LT((t - b).head<2>().norm(), 0.04 / 3 + 1e-9) << top << " on " << below;
    EXPECT_NEAR(t.z() - b.z(), scene.body(top).bottom_offset + scene.body(below).bottom_offset,
                1e-6)
        << top << " on " << below;
    EXPECT_EQ(end.attachment(top), nullptr) << top;
  }
  // And the same trajectories are collision-free in the other collision plugin.
  YAML::Node settings(YAML::NodeType::Map);
  settings["plugin"] = "fcl";
  auto world = pipeline.makeWorld("fcl", settings);
  populateCollisionWorld(outcome.initial_state->scene, *world);
  const TrajectoryValidation validation =
      pipeline.domain().validate(*problem, outcome.trajectories, *world);
  EXPECT_TRUE(validation.valid) << validation.first_failure;
}

}  // namespace
}  // namespace refinery
