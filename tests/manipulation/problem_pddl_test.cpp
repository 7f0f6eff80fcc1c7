// The generated PDDL problem with the pick-place domain and the ff planner, and what
// failure facts do to the plan: the symbolic half of replanning, without geometry.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "manipulation/scenarios.h"
#include "manipulation/symbols.h"
#include "pick_place_fixture.h"
#include "refinery/error.h"
#include "refinery/pddl/task.h"
#include "refinery/pddl/validator.h"

namespace refinery {
namespace {

std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class ProblemPddl : public ::testing::Test {
 protected:
  void SetUp() override {
    robot_ = RobotModel::load(test::pr2LiteUrdf());
    arms_ = findArms(*robot_);
    domain_ = readText(test::pickPlaceDomain());
    PluginLoader loader(test::buildTreePlugins());
    ff_ = test::makePlugin<TaskPlanner>(loader, "ff", "{}", robot_, "plugins.task_planner");
  }

  /// Plans for `problem` with `facts`; the plan is checked by the independent validator.
  std::vector<PlanStep> plan(const ManipulationProblem& problem,
                             const std::vector<std::string>& facts) {
    pddl::Task task(pddl::Task::parseDomain(domain_, "pick_place.pddl"),
                    pickPlacePddlProblem(problem, arms_));
    for (const auto& fact : facts) task.addInitFact(fact);
    const TaskPlanResult result = ff_->plan(task, Deadline::in(10.0));
    EXPECT_TRUE(result.solved()) << result.message << "\n" << task.problemText();
    const pddl::PlanValidation validation = pddl::validatePlan(task, result.plan);
    EXPECT_TRUE(validation.valid) << validation.message;
    return result.plan;
  }

  std::shared_ptr<const RobotModel> robot_;
  std::vector<ArmInfo> arms_;
  std::string domain_;
  PluginPtr<TaskPlanner> ff_;
};

/// The index of the first step with this action and object (second argument), or -1.
int find(const std::vector<PlanStep>& plan, const std::string& action, const std::string& object) {
  for (std::size_t i = 0; i < plan.size(); ++i) {
    if (plan[i].action == action && plan[i].arguments.size() > 1 && plan[i].arguments[1] == object)
      return static_cast<int>(i);
  }
  return -1;
}

TEST_F(ProblemPddl, ArmsOfPr2LiteAreLeftAndRight) {
  ASSERT_EQ(arms_.size(), 2u);
  std::vector<std::string> names{arms_[0].name, arms_[1].name};
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"left", "right"}));
  for (const auto& arm : arms_) {
    EXPECT_EQ(arm.group, arm.name + "_arm");
    EXPECT_FALSE(arm.hand_links.empty());
  }
}

TEST_F(ProblemPddl, ClearProblemIsAGraspThenAPutdown) {
  const auto problem = generateScenario(paperScenario(1, 3));
  const auto steps = plan(problem, {});
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].action, "grasp");
  EXPECT_EQ(steps[0].arguments[1], "can1");
  EXPECT_EQ(steps[0].arguments[2], graspSymbol("can1", steps[0].arguments[0]));
  EXPECT_EQ(steps[0].arguments[3], startBaseSymbol());
  EXPECT_EQ(steps[1].action, "putdown");
  EXPECT_EQ(steps[1].arguments[0], steps[0].arguments[0]);  // the arm that holds it
  EXPECT_EQ(steps[1].arguments[1], "can1");
  EXPECT_EQ(steps[1].arguments[2], putdownSymbol("target", steps[0].arguments[0]));
  EXPECT_EQ(steps[1].arguments[3], "target");
}

TEST_F(ProblemPddl, ObstructedGraspsMakeThePlanMoveTheBlockerFirst) {
  const auto problem = generateScenario(paperScenario(1, 3));
  ASSERT_EQ(problem.scene->bodyNames(BodyKind::Movable),
            (std::vector<std::string>{"can1", "can2"}));
  const auto steps =
      plan(problem, {"(obstructs can2 gp_can1_left can1)", "(obstructs can2 gp_can1_right can1)"});
  const int grasp2 = find(steps, "grasp", "can2");
  const int put2 = find(steps, "putdown", "can2");
  const int grasp1 = find(steps, "grasp", "can1");
  const int put1 = find(steps, "putdown", "can1");
  ASSERT_GE(grasp2, 0);
  ASSERT_GT(put2, grasp2);
  ASSERT_GT(grasp1, put2);  // only once can2 is out of the way
  ASSERT_GT(put1, grasp1);
  // can2 goes to a stash region, can1 to the goal.
  const std::string stash = steps[put2].arguments[3];
  EXPECT_NE(std::find(problem.stash_regions.begin(), problem.stash_regions.end(), stash),
            problem.stash_regions.end())
      << stash;
  EXPECT_EQ(steps[put1].arguments[3], "target");
}

// A blocker that was in the way standing in a location is in the way again when it is put
// back there ((obstructs-from ...)): the plan must put it down somewhere else before it
// uses the grasp. Without that memory, taking can2 out of a stash and putting it straight
// back cleared the obstruction symbolically, and refinement failed again.
TEST_F(ProblemPddl, ABlockerPutBackWhereItWasInTheWayObstructsAgain) {
  // can1 and can2 on the paper's table, two stash squares beside them.
  ManipulationProblem problem =
      test::paperTableProblem(0.78, 0.05, 0.80, -0.24, [](SceneBuilder& b) {
        const Shape can = Shape::cylinder(0.04, 0.2);
        b.addMovable("can2", can, b.poseOn("table", can, 0.70, 0.05));
        b.addRegionOn("stash1", "table", 0.80, 0.25, Eigen::Vector2d(0.12, 0.12));
        b.addRegionOn("stash2", "table", 0.80, 0.45, Eigen::Vector2d(0.12, 0.12));
      });
  problem.stash_regions = {"stash1", "stash2"};
  const std::string first = "stash1";
  const auto steps =
      plan(problem, {"(obstructs can2 gp_can1_left can1)", "(obstructs can2 gp_can1_right can1)",
                     "(obstructs-from can2 " + first + " gp_can1_left can1)",
                     "(obstructs-from can2 " + first + " gp_can1_right can1)"});
  const int grasp1 = find(steps, "grasp", "can1");
  ASSERT_GE(grasp1, 0);
  // The last putdown of can2 before can1's grasp is not into the first stash region.
  int last_put2 = -1;
  for (int i = 0; i < grasp1; ++i) {
    if (steps[i].action == "putdown" && steps[i].arguments[1] == "can2") last_put2 = i;
  }
  ASSERT_GE(last_put2, 0);
  EXPECT_NE(steps[last_put2].arguments[3], first);
  // The same facts with can2 put back into `first` in the plan are invalid: the validator
  // applies the conditional effect too.
  pddl::Task task(pddl::Task::parseDomain(domain_, "pick_place.pddl"),
                  pickPlacePddlProblem(problem, arms_));
  for (const auto& fact :
       {"(obstructs can2 gp_can1_left can1)", "(obstructs can2 gp_can1_right can1)"})
    task.addInitFact(fact);
  task.addInitFact("(obstructs-from can2 " + first + " gp_can1_left can1)");
  task.addInitFact("(obstructs-from can2 " + first + " gp_can1_right can1)");
  std::vector<PlanStep> back = steps;
  back[last_put2].arguments[2] = "pd_" + first + "_" + back[last_put2].arguments[0];
  back[last_put2].arguments[3] = first;
  EXPECT_FALSE(pddl::validatePlan(task, back).valid);
}

TEST_F(ProblemPddl, OneObstructedArmIsAvoidedWithoutMovingTheBlocker) {
  const auto problem = generateScenario(paperScenario(1, 3));
  const auto steps = plan(problem, {"(obstructs can2 gp_can1_left can1)"});
  const int grasp1 = find(steps, "grasp", "can1");
  ASSERT_GE(grasp1, 0);
  // Either the other arm's grasp, or the left one after can2 was put down.
  if (steps[grasp1].arguments[2] == "gp_can1_left") {
    const int put2 = find(steps, "putdown", "can2");
    EXPECT_GE(put2, 0);
    EXPECT_LT(put2, grasp1);
  }
}

TEST_F(ProblemPddl, BaseMotionProblemsMoveTheBase) {
  auto problem = generateScenario(paperScenario(5, 2));
  // As reach decides for scenario 5 (reach_test.cpp): nothing is reached from the start,
  // everything from a base pose near it.
  for (const auto& name : problem.scene->bodyNames(BodyKind::Movable)) {
    problem.arms_reaching[name] = {};
    problem.base_targets.insert(name);
  }
  for (const auto& region : problem.scene->regions()) {
    problem.arms_reaching[region.name] = {};
    problem.base_targets.insert(region.name);
  }
  const auto steps = plan(problem, {});
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps[0].action, "move-base");
  EXPECT_EQ(steps[0].arguments[0], startBaseSymbol());
  const int grasp1 = find(steps, "grasp", "can1");
  ASSERT_GT(grasp1, 0);
  EXPECT_EQ(steps[grasp1].arguments[3], baseSymbol("can1"));
}

// An object only the left arm reaches from the start, a goal only the right arm reaches:
// no arm does both from there, so the plan drives (to the object's or the goal's base
// pose), where every arm may try. Before base poses were facts for every target, reach
// pruned this problem as unsolvable.
TEST_F(ProblemPddl, AnObjectAndAGoalReachedByDifferentArmsAreSolvedByDriving) {
  auto problem = generateScenario(paperScenario(1, 3));
  for (const auto& name : problem.scene->bodyNames(BodyKind::Movable)) {
    problem.arms_reaching[name] = {"left"};
    problem.base_targets.insert(name);
  }
  for (const auto& region : problem.scene->regions()) {
    problem.arms_reaching[region.name] = {"right"};
    problem.base_targets.insert(region.name);
  }
  const auto steps = plan(problem, {});
  ASSERT_FALSE(steps.empty());
  EXPECT_NE(std::find_if(steps.begin(), steps.end(),
                         [](const PlanStep& s) { return s.action == "move-base"; }),
            steps.end());
  const int put1 = find(steps, "putdown", "can1");
  ASSERT_GE(put1, 0);
  EXPECT_EQ(steps[put1].arguments[3], "target");
}

// PDDL folds case: the plan comes back lower-cased and is spelled again as the scene
// writes its names, pose references included; a name PDDL cannot hold is a located error.
TEST_F(ProblemPddl, PlansComeBackSpelledAsTheSceneWritesNames) {
  auto sceneWith = [](const std::vector<std::string>& cans) {
    const PaperTableLayout layout;
    SceneBuilder builder;
    addPaperTable(builder, layout);
    const Shape can = Shape::cylinder(layout.can_radius, layout.can_height);
    double y = 0.05;
    for (const auto& name : cans) {
      builder.addMovable(name, can, builder.poseOn("table", can, 0.78, y));
      y += 0.15;
    }
    builder.addRegionOn("Target", "table", 0.80, -0.24, Eigen::Vector2d(0.12, 0.12));
    return builder.build();
  };
  ManipulationProblem problem;
  problem.scene = sceneWith({"Can1"});
  problem.goal = {{"Can1", "Target"}};
  EXPECT_NO_THROW(requirePddlNames(problem, arms_, "test.yaml: problem"));
  std::vector<PlanStep> steps = plan(problem, {});
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].arguments[1], "can1");  // as the planner returns it
  respell(steps, pddlSpellings(problem, arms_));
  EXPECT_EQ(steps[0].arguments[1], "Can1");
  EXPECT_EQ(steps[0].arguments[2], graspSymbol("Can1", steps[0].arguments[0]));
  EXPECT_EQ(steps[1].arguments[2], putdownSymbol("Target", steps[0].arguments[0]));
  EXPECT_EQ(steps[1].arguments[3], "Target");

  problem.scene = sceneWith({"Can1", "CAN1"});
  const std::string twins =
      test::configErrorOf([&] { requirePddlNames(problem, arms_, "test.yaml: problem"); });
  EXPECT_NE(twins.find("'Can1' and 'CAN1' differ only in case"), std::string::npos) << twins;
  problem.scene = sceneWith({"my can"});
  const std::string spaced =
      test::configErrorOf([&] { requirePddlNames(problem, arms_, "test.yaml: problem"); });
  EXPECT_NE(spaced.find("test.yaml: problem: the name 'my can' cannot be a PDDL name"),
            std::string::npos)
      << spaced;
}

// A fixed-base, one-armed robot (the Panda): the problem has no base pose and no robot-at
// or reaches facts, its plan no move-base, its grasps and putdowns no base argument, and
// the one arm gives one grasp and one putdown type. A base pose left in the problem would
// be an unknown type of the fixed-base domain, so the planner would fail.
TEST_F(ProblemPddl, AFixedBaseRobotsProblemHasNoBasePoses) {
  const auto panda = RobotModel::load(test::sourceDir() / "examples/models/panda/panda.urdf");
  const std::vector<ArmInfo> arm = findArms(*panda);
  ASSERT_EQ(arm.size(), 1u);
  auto problem = generateScenario(paperScenario(1, 3));
  problem.fixed_base = true;  // as reach decides for a robot without a base group
  const std::string domain =
      readText(test::sourceDir() / "plugins/pick_place/pick_place_fixed_base.pddl");
  EXPECT_EQ(domain.find("base_pose"), std::string::npos);
  pddl::Task task(pddl::Task::parseDomain(domain, "fixed_base.pddl"),
                  pickPlacePddlProblem(problem, arm));
  task.addInitFact("(obstructs can2 gp_can1_arm can1)");
  const std::string text = task.problemText();
  for (const char* absent : {"base_pose", "bp_", "robot-at", "reaches"})
    EXPECT_EQ(text.find(absent), std::string::npos) << absent << " in\n" << text;
  const TaskPlanResult result = ff_->plan(task, Deadline::in(10.0));
  ASSERT_TRUE(result.solved()) << result.message << "\n" << text;
  EXPECT_TRUE(pddl::validatePlan(task, result.plan).valid);
  ASSERT_EQ(result.plan.size(), 4u);  // can2 out of the way first, then can1
  for (const PlanStep& step : result.plan) {
    EXPECT_NE(step.action, "move-base");
    EXPECT_EQ(step.arguments[0], "arm");
    EXPECT_EQ(step.arguments.size(), step.action == "grasp" ? 3u : 4u) << step.toString();
    EXPECT_EQ(parameterTypeOf(step.arguments[2], arm),
              step.action == "grasp" ? "grasp_pose_arm" : "putdown_pose_arm");
  }
}

TEST_F(ProblemPddl, UnknownFactsArePddlErrors) {
  const auto problem = generateScenario(paperScenario(1, 3));
  pddl::Task task(pddl::Task::parseDomain(domain_, "pick_place.pddl"),
                  pickPlacePddlProblem(problem, arms_));
  EXPECT_THROW(task.addInitFact("(obstructs can9 gp_can1_left can1)"), PddlError);
}

}  // namespace
}  // namespace refinery
