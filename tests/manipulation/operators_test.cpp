// The operators of the pick-place interface layer through ManipulationPlan, on small
// hand-built scenes at the paper's table with pr2_lite: a clear pick and place, grasps
// that cannot work, the failure-to-fact translation, base-pose feasibility, the arms'
// postures for base motion and the idle arm. Over 500 lines because each test builds the
// small scene it needs next to its assertions; they share tableProblem and the rig.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "manipulation/idle_arms.h"
#include "manipulation/scenarios.h"
#include "manipulation/validation.h"
#include "pick_place_fixture.h"
#include "refinery/error.h"
#include "refinery/refinement/refiner.h"

namespace refinery {
namespace {

using test::parameterNamed;
using test::step;
using test::valueOf;

constexpr double kTableX = 1.0;

/// The paper's table, can1 at (can_x, can_y), the target square at (0.80, -0.24), and
/// whatever `extra` adds; the robot at `base` with its arms untucked.
ManipulationProblem tableProblem(double can_x, double can_y,
                                 const std::function<void(SceneBuilder&)>& extra = nullptr,
                                 const Eigen::Vector3d& base = Eigen::Vector3d::Zero()) {
  return test::paperTableProblem(can_x, can_y, 0.80, -0.24, extra, base);
}

const std::vector<PlanStep> kPickPlace{
    step("grasp", {"left", "can1", "gp_can1_left", "bp_start"}),
    step("putdown", {"left", "can1", "pd_target_left", "target", "bp_start"})};

TEST(PickPlaceOperators, ClearPickAndPlaceRefinesAndLeavesTheCanInTheTarget) {
  const ManipulationProblem problem = tableProblem(0.78, 0.05);
  for (std::uint64_t seed : {1, 2}) {
    test::OperatorRig rig(problem, "uniform", "bullet", seed);
    ManipulationPlan refinement(problem, kPickPlace, rig.initial(), rig.resources());
    ASSERT_EQ(refinement.operatorCount(), 2u);
    EXPECT_EQ(refinement.operatorName(0), "(grasp left can1 gp_can1_left bp_start)");
    Rng rng(seed);
    RandomizedRefinementSettings settings;
    // Bounded by max_iterations; a wall-clock deadline would make it depend on the load.
    const RefinementResult result = refineRandomized(refinement, settings, rng, Deadline::never());
    ASSERT_TRUE(result.solved) << "seed " << seed << ": " << result.message;
    EXPECT_GE(refinement.stats().mp_calls, 2u);

    const GeometricState& final_state = refinement.finalState();
    EXPECT_EQ(final_state.scene.attachment("can1"), nullptr);
    EXPECT_EQ(final_state.scene.heldBy(rig.arms()[0].tip_link), "");
    const Pose can = final_state.scene.pose("can1");
    const SceneRegion& target = problem.scene->region("target");
    // Its bottom rests on the square (released a few mm above, then set down).
    const Eigen::Vector3d bottom =
        can.translation() - Eigen::Vector3d(0, 0, problem.scene->body("can1").bottom_offset);
    EXPECT_TRUE(target.contains(bottom)) << bottom.transpose();
    EXPECT_FALSE(target.contains(problem.scene->body("can1").pose.translation() -
                                 Eigen::Vector3d(0, 0, problem.scene->body("can1").bottom_offset)));

    const std::vector<Trajectory> trajectories = refinement.trajectories();
    std::vector<std::string> phases;
    for (const auto& t : trajectories) phases.push_back(t.phase);
    EXPECT_EQ(phases, (std::vector<std::string>{"transit", "approach", "lift", "transit", "place",
                                                "retreat"}));
    for (const auto& t : trajectories) {
      EXPECT_EQ(t.group, "left_arm");
      EXPECT_GE(t.waypoints.size(), 2u) << t.phase;
      EXPECT_EQ(t.joint_names.size(), static_cast<std::size_t>(t.waypoints.front().size()));
      ASSERT_NE(t.start, nullptr);
    }
    EXPECT_EQ(trajectories[0].action, refinement.operatorName(0));
    EXPECT_EQ(trajectories[5].action, refinement.operatorName(1));
    // Carried: can1 is attached during the putdown's transit, not during the first one.
    EXPECT_TRUE(trajectories[0].attached.empty());
    ASSERT_EQ(trajectories[3].attached.size(), 1u);
    EXPECT_EQ(trajectories[3].attached[0].first, "can1");
    // The pieces join up: each starts where the one before ended.
    for (std::size_t i = 1; i < trajectories.size(); ++i) {
      EXPECT_LT((trajectories[i].waypoints.front() - trajectories[i - 1].waypoints.back())
                    .cwiseAbs()
                    .maxCoeff(),
                1e-6)
          << trajectories[i].phase;
    }
    // Planned in bullet; the other collision plugin must agree that the motion is free.
    auto fcl = test::makePlugin<CollisionWorld>(rig.loader(), "fcl", "{}", rig.robot(),
                                                "plugins.collision_world", seed);
    populateCollisionWorld(rig.initial().scene, *fcl);
    const TrajectoryValidation validation = validateTrajectories(trajectories, *fcl, rig.arms());
    EXPECT_TRUE(validation.valid) << "seed " << seed << ": " << validation.first_failure;
    EXPECT_GT(validation.states_checked, 0u);
  }
}

TEST(PickPlaceOperators, PreGraspInsideTheObjectIsAPreconditionViolationOfTheGrasp) {
  const ManipulationProblem problem = tableProblem(0.78, 0.05);
  test::OperatorRig rig(problem);
  ManipulationPlan refinement(problem, kPickPlace, rig.initial(), rig.resources());
  const int gp = parameterNamed(refinement, "gp_can1_left");
  ASSERT_GE(gp, 0);
  EXPECT_FALSE(refinement.assign(gp, valueOf({0.01, 0.0, 0.0})));  // 1 cm from the axis
  const StepOutcome outcome = refinement.motionPlan(0);
  ASSERT_EQ(outcome.kind, StepOutcome::Kind::PreconditionViolation) << outcome.detail;
  EXPECT_EQ(outcome.violated_parameters, std::vector<int>{gp});
  EXPECT_NE(outcome.predicate.find("gp_can1_left"), std::string::npos) << outcome.predicate;
  EXPECT_EQ(refinement.stats().mp_calls, 0u);  // found before any motion planning
  EXPECT_EQ(refinement.stats().precondition_violations, 1u);
  // The same grasp 12 cm out on the robot's side is fine.
  EXPECT_TRUE(refinement.assign(gp, valueOf({-0.12, 0.0, 0.0})));
}

TEST(PickPlaceOperators, GraspTowardAWalledInObjectFailsNamingTheWall) {
  // A fixed wall on the table between the robot and can1, taller than the can.
  const ManipulationProblem problem = tableProblem(0.80, 0.05, [](SceneBuilder& b) {
    const Shape wall = Shape::box(0.02, 0.40, 0.32);
    b.addFixed("wall", wall, b.poseOn("table", wall, 0.725, 0.05));
  });
  test::OperatorRig rig(problem);
  ManipulationPlan refinement(problem, kPickPlace, rig.initial(), rig.resources());
  const int gp = parameterNamed(refinement, "gp_can1_left");
  // From the robot's side, through the wall: IK works, the motion does not.
  EXPECT_TRUE(refinement.assign(gp, valueOf({-0.14, 0.0, 0.0})));
  const StepOutcome outcome = refinement.motionPlan(0);
  ASSERT_FALSE(outcome.ok());
  bool names_wall = false;
  for (const auto& c : outcome.collisions.contacts)
    names_wall = names_wall || c.body_a == "wall" || c.body_b == "wall";
  EXPECT_TRUE(names_wall) << outcome.detail;
  // The straight approach is checked before the transit is planned: a grasp it rules out
  // costs no motion-planner call.
  EXPECT_EQ(outcome.kind, StepOutcome::Kind::PreconditionViolation) << outcome.detail;
  EXPECT_NE(outcome.predicate.find("collision-free approach"), std::string::npos)
      << outcome.predicate;
  EXPECT_EQ(refinement.stats().mp_calls, 0u);
  // A fixed obstacle is no obstruction the task planner could remove.
  EXPECT_TRUE(refinement.failureFacts(0, outcome).empty());
}

TEST(PickPlaceOperators, FailureFactsNameMovableBlockersOnly) {
  const ManipulationProblem problem = tableProblem(0.78, 0.05, [](SceneBuilder& b) {
    const Shape can = Shape::cylinder(0.05, 0.25);
    b.addMovable("can2", can, b.poseOn("table", can, 0.78, 0.20));
    b.addMovable("can3", can, b.poseOn("table", can, 0.92, 0.20));
    const Shape post = Shape::cylinder(0.012, 0.3);
    b.addFixed("post", post, b.poseOn("table", post, 0.92, -0.05));
  });
  test::OperatorRig rig(problem);
  ManipulationPlan refinement(problem, kPickPlace, rig.initial(), rig.resources());
  StepOutcome outcome;
  outcome.kind = StepOutcome::Kind::MotionFailure;
  auto contact = [](const std::string& a, const std::string& b) {
    Contact c;
    c.body_a = a;
    c.body_b = b;
    return c;
  };
  outcome.collisions.contacts = {contact("l_gripper_palm_link", "can2"), contact("can1", "table"),
                                 contact("post", "l_forearm_link"), contact("can2", "can3"),
                                 contact("l_gripper_palm_link", "can1")};
  const auto grasp_facts = refinement.failureFacts(0, outcome);
  EXPECT_EQ(grasp_facts, (std::vector<std::string>{"(obstructs can2 gp_can1_left can1)",
                                                   "(obstructs can3 gp_can1_left can1)"}));
  const auto putdown_facts = refinement.failureFacts(1, outcome);
  EXPECT_EQ(putdown_facts, (std::vector<std::string>{"(obstructs can2 pd_target_left can1)",
                                                     "(obstructs can3 pd_target_left can1)"}));
  // A blocker standing in a location says so too: put back there, it is in the way again.
  ManipulationProblem stashed = tableProblem(0.78, 0.05, [](SceneBuilder& b) {
    const Shape can = Shape::cylinder(0.05, 0.25);
    b.addMovable("can2", can, b.poseOn("table", can, 0.78, 0.20));
    b.addRegionOn("stash1", "table", 0.78, 0.20, Eigen::Vector2d(0.12, 0.12));
  });
  stashed.stash_regions = {"stash1"};
  test::OperatorRig stash_rig(stashed);
  ManipulationPlan in_stash(stashed, kPickPlace, stash_rig.initial(), stash_rig.resources());
  outcome.collisions.contacts = {contact("l_gripper_palm_link", "can2")};
  EXPECT_EQ(in_stash.failureFacts(0, outcome),
            (std::vector<std::string>{"(obstructs can2 gp_can1_left can1)",
                                      "(obstructs-from can2 stash1 gp_can1_left can1)"}));
  // Tables, fixed obstacles, robot links and the handled object itself make no fact.
  outcome.collisions.contacts = {contact("can1", "table"), contact("post", "l_forearm_link"),
                                 contact("l_gripper_palm_link", "can1")};
  EXPECT_TRUE(refinement.failureFacts(0, outcome).empty());
  outcome.collisions.contacts.clear();
  EXPECT_TRUE(refinement.failureFacts(0, outcome).empty());
  // The arm against the robot itself (the other arm at home): out of reach from there.
  outcome.collisions.contacts = {contact("l_forearm_link", "r_elbow_flex_link")};
  EXPECT_EQ(refinement.failureFacts(1, outcome),
            (std::vector<std::string>{"(out-of-reach pd_target_left bp_start)"}));
  // No IK solution for a pose from its base pose: the plan must try another arm or base.
  outcome.kind = StepOutcome::Kind::PreconditionViolation;
  outcome.predicate = "(ik-feasible pd_target_left)";
  EXPECT_EQ(refinement.failureFacts(1, outcome),
            (std::vector<std::string>{"(out-of-reach pd_target_left bp_start)"}));
}

TEST(PickPlaceOperators, AnOutOfReachFactOtherStepsOfThePoseRefuteIsNotRaised) {
  // A pose reference used by two steps (can1 grasped, put down, grasped again): once the
  // first grasp found an IK solution, the pose is not out of reach from there, and a later
  // IK failure of that step raises no fact (it would cost every step of the pose a detour).
  const ManipulationProblem problem = tableProblem(0.78, 0.05);
  const std::vector<PlanStep> twice{
      step("grasp", {"left", "can1", "gp_can1_left", "bp_start"}),
      step("putdown", {"left", "can1", "pd_target_left", "target", "bp_start"}),
      step("grasp", {"left", "can1", "gp_can1_left", "bp_start"}),
      step("putdown", {"left", "can1", "pd_target_left", "target", "bp_start"})};
  StepOutcome no_ik;
  no_ik.kind = StepOutcome::Kind::PreconditionViolation;
  no_ik.predicate = "(ik-feasible gp_can1_left)";
  const std::vector<std::string> fact{"(out-of-reach gp_can1_left bp_start)"};
  test::OperatorRig rig(problem);
  {
    ManipulationPlan untried(problem, twice, rig.initial(), rig.resources());
    EXPECT_EQ(untried.failureFacts(0, no_ik), fact);  // nothing refutes it yet
  }
  for (const auto* plan : {&twice, &kPickPlace}) {
    ManipulationPlan refinement(problem, *plan, rig.initial(), rig.resources());
    const int gp = parameterNamed(refinement, "gp_can1_left");
    ASSERT_TRUE(refinement.assign(gp, valueOf({-0.12, 0.0, 0.0})));
    const StepOutcome reached = refinement.motionPlan(0);
    ASSERT_NE(reached.predicate.rfind("(ik-feasible ", 0), 0u) << reached.detail;
    // Used by one step only, the fact stays: it changes one step of the next plan.
    EXPECT_EQ(refinement.failureFacts(0, no_ik),
              plan == &twice ? std::vector<std::string>{} : fact);
  }
}

TEST(PickPlaceOperators, BasePoseInsideTheTableIsInfeasibleBesideItFeasible) {
  // The robot starts away from the table and drives to can1.
  const ManipulationProblem problem =
      tableProblem(0.78, 0.05, nullptr, Eigen::Vector3d(-0.6, 0.0, 0.0));
  const std::vector<PlanStep> plan{step("move-base", {"bp_start", "bp_can1"}),
                                   step("grasp", {"left", "can1", "gp_can1_left", "bp_can1"})};
  test::OperatorRig rig(problem);
  ManipulationPlan refinement(problem, plan, rig.initial(), rig.resources());
  const int bp = parameterNamed(refinement, "bp_can1");
  ASSERT_GE(bp, 0);
  EXPECT_EQ(refinement.parameters()[bp].type, "base_pose");
  EXPECT_FALSE(refinement.parameters()[bp].fixed);
  EXPECT_TRUE(refinement.parameters()[parameterNamed(refinement, "bp_start")].fixed);
  // Relative to can1: at the table's centre, or 0.3 m further in than can1, the torso
  // stands in the table top.
  EXPECT_FALSE(refinement.assign(bp, valueOf({kTableX - 0.78, -0.05})));
  EXPECT_FALSE(refinement.assign(bp, valueOf({0.30, 0.0})));
  // Half a metre back, facing the table, is clear of it.
  EXPECT_TRUE(refinement.assign(bp, valueOf({-0.50, 0.0})));
  EXPECT_EQ(refinement.stats().ik_calls, 3u);
  EXPECT_EQ(refinement.stats().ik_failures, 2u);
  // Uniform samples over the 1 m square around can1 land on both sides.
  Rng rng(3);
  int feasible = 0;
  for (int i = 0; i < 40; ++i) feasible += refinement.sample(bp, rng) ? 1 : 0;
  EXPECT_GT(feasible, 0);
  EXPECT_LT(feasible, 40);
  EXPECT_EQ(refinement.stats().samples, 43u);
}

// `base_square` (the domain's setting) is the side of the square of base poses around a
// target: the paper's 1 m by default, wider for a robot that must stand farther back.
TEST(PickPlaceOperators, BaseSquareSetsTheBoundsOfBasePoses) {
  const ManipulationProblem problem =
      tableProblem(0.78, 0.05, nullptr, Eigen::Vector3d(-0.6, 0.0, 0.0));
  const std::vector<PlanStep> plan{step("move-base", {"bp_start", "bp_can1"})};
  test::OperatorRig rig(problem);
  for (const double side : {1.0, 1.8}) {
    ManipulationResources resources = rig.resources();
    if (side != 1.0) resources.settings.base_square = side;
    ManipulationPlan refinement(problem, plan, rig.initial(), resources);
    const Bounds& bounds = refinement.parameters()[parameterNamed(refinement, "bp_can1")].bounds;
    EXPECT_EQ(bounds.lower, Eigen::Vector2d(-side / 2, -side / 2)) << side;
    EXPECT_EQ(bounds.upper, Eigen::Vector2d(side / 2, side / 2)) << side;
  }
}

// `base_motion_arms: {..., when: needed}`: the base drives with the arms as they are, and
// only when that fails (here a post stands where the untucked left hand arrives) do they
// tuck; an arm whose old posture collides at the new base pose stays tucked.
TEST(PickPlaceOperators, ArmsTuckForBaseMotionOnlyWhenNeeded) {
  const Eigen::Vector3d start(-0.6, 0.0, 0.0);
  const Eigen::Vector2d can(0.78, 0.05);
  const Eigen::Vector2d offset(-0.50, 0.0);  // the base pose bp_can1, relative to can1
  // Where the untucked left palm is, relative to the base, at the start.
  const ManipulationProblem clear = tableProblem(can.x(), can.y(), nullptr, start);
  test::OperatorRig probe(clear);
  const RobotState& at_start = probe.initial().robot;
  const Eigen::Vector3d palm =
      at_start.linkPose(at_start.model().linkIndex("l_gripper_palm_link")).translation() - start;
  const Eigen::Vector3d arrival = Eigen::Vector3d(can.x() + offset.x(), can.y(), 0.0) + palm;
  const ManipulationProblem posted = tableProblem(
      can.x(), can.y(),
      [&](SceneBuilder& b) {
        b.addMovable("post", Shape::box(0.06, 0.06, 0.06), Pose(Eigen::Translation3d(arrival)));
      },
      start);
  const std::vector<PlanStep> plan{step("move-base", {"bp_start", "bp_can1"})};
  const auto phasesOf = [&](const ManipulationProblem& problem, bool tuck) {
    test::OperatorRig rig(problem);
    ManipulationResources resources = rig.resources();
    if (tuck) {
      resources.settings.tuck_states = {{"left_arm", "tucked"}, {"right_arm", "tucked"}};
      resources.settings.carry_states = {{"left_arm", "carry"}, {"right_arm", "carry"}};
      resources.settings.tuck_only_when_needed = true;
    }
    ManipulationPlan refinement(problem, plan, rig.initial(), resources);
    EXPECT_TRUE(refinement.assign(parameterNamed(refinement, "bp_can1"), valueOf({-0.50, 0.0})));
    const StepOutcome outcome = refinement.motionPlan(0);
    std::vector<std::string> phases;
    for (const Trajectory& t : refinement.trajectories()) phases.push_back(t.phase);
    if (!outcome.ok()) phases.push_back("failed: " + outcome.detail);
    return phases;
  };
  using Phases = std::vector<std::string>;
  // Nothing in the way: one base motion, no tucking.
  EXPECT_EQ(phasesOf(clear, true), Phases{"base"});
  // The post where the left hand arrives: without tucking the motion fails naming it...
  const Phases untucked = phasesOf(posted, false);
  ASSERT_EQ(untucked.size(), 1u);
  EXPECT_NE(untucked[0].find("l_gripper_palm_link ~ post"), std::string::npos) << untucked[0];
  // ...with `when: needed` both arms tuck, the base drives, the right arm unfolds again
  // and the left one, whose old posture is in the post, stays tucked.
  EXPECT_EQ(phasesOf(posted, true), (Phases{"tuck", "tuck", "base", "untuck"}));
}

TEST(PickPlaceOperators, TheHoldingArmFoldsInFirstWhereTheFreeArmsTuckMeetsIt) {
  // The left hand holds a bead where the right arm's tuck would meet it (found by a random
  // search: the right tucked_apart forearm meets the left hand there): tucking the free arm first
  // cannot work; carrying first, then tucking, does (carry and tucked_apart are clear of
  // each other).
  const Eigen::Vector3d start(-0.6, 0.0, 0.0);
  const ManipulationProblem problem = tableProblem(
      0.78, 0.05,
      [](SceneBuilder& b) {
        b.addMovable("bead", Shape::box(0.01, 0.01, 0.01),
                     Pose(Eigen::Translation3d(-2.0, 0.0, 0.005)));
      },
      start);
  test::OperatorRig rig(problem);
  GeometricState holding = rig.initial();
  const JointGroup& left = rig.robot()->group("left_arm");
  Eigen::VectorXd grasped(7);
  grasped << -0.057, 0.001, 2.073, -1.909, 0.682, -1.31, 0.221;
  holding.robot.setGroupPositions(left, grasped);
  holding.scene.attach("bead", armOfGroup(rig.arms(), "left_arm")->tip_link, Pose::Identity());
  ManipulationResources resources = rig.resources();
  resources.settings.tuck_states = {{"left_arm", "tucked_apart"}, {"right_arm", "tucked_apart"}};
  resources.settings.carry_states = {{"left_arm", "carry"}, {"right_arm", "carry"}};
  ManipulationPlan refinement(problem, {step("move-base", {"bp_start", "bp_can1"})}, holding,
                              resources);
  ASSERT_TRUE(refinement.assign(parameterNamed(refinement, "bp_can1"), valueOf({-0.50, 0.0})));
  const StepOutcome outcome = refinement.motionPlan(0);
  ASSERT_TRUE(outcome.ok()) << outcome.detail;
  std::vector<std::string> phases;
  for (const Trajectory& t : refinement.trajectories()) phases.push_back(t.phase + " " + t.group);
  EXPECT_EQ(phases, (std::vector<std::string>{"carry left_arm", "tuck right_arm", "base base",
                                              "untuck right_arm"}));
  EXPECT_GE(refinement.stats().mp_calls, 4u);  // the failed first order's call counts too
}

// pr2_lite at tableProblem's table, for the idle-arm tests: its start state and both arms.
struct TwoArmTable {
  ManipulationProblem problem = tableProblem(0.78, 0.05);
  test::OperatorRig rig{problem};
  GeometricState state = rig.initial();
  const ArmInfo* left = armOfGroup(rig.arms(), "left_arm");
  const ArmInfo* right = armOfGroup(rig.arms(), "right_arm");
};

// Which idle arm a failure names (idle_arms.h): another arm's links, or what its hand
// holds, against the working arm; never the working arm against itself or the scenery.
TEST(PickPlaceOperators, TheIdleArmInTheWayIsTheOneItsLinksOrItsObjectName) {
  TwoArmTable t;
  const ArmInfo* left = t.left;
  const ArmInfo* right = t.right;
  GeometricState& state = t.state;
  test::OperatorRig& rig = t.rig;
  ASSERT_NE(left, nullptr);
  ASSERT_NE(right, nullptr);
  state.scene.attach("can1", left->tip_link, Pose::Identity());
  auto idleFor = [&](const ArmInfo& working, const std::string& a, const std::string& b) {
    CollisionReport report;
    report.contacts.push_back({a, b});
    std::string names;
    for (const ArmInfo* arm : detail::idleArmsInTheWay(report, &working, state, rig.arms()))
      names += arm->name + " ";
    return names;
  };
  EXPECT_EQ(idleFor(*right, "r_forearm_link", "l_elbow_flex_link"), "left ");
  EXPECT_EQ(idleFor(*right, "can1", "r_gripper_palm_link"), "left ");  // what left holds
  EXPECT_EQ(idleFor(*left, "r_wrist_flex_link", "l_forearm_link"), "right ");
  EXPECT_EQ(idleFor(*right, "r_forearm_link", "table"), "");
  EXPECT_EQ(idleFor(*right, "r_forearm_link", "r_upper_arm_link"), "");
  EXPECT_EQ(idleFor(*right, "l_forearm_link", "base_link"), "");
  // A base motion has no working arm: every arm a contact names is in the way.
  CollisionReport driving;
  driving.contacts.push_back({"table", "can1"});  // what the left hand holds
  const auto in_the_way = detail::idleArmsInTheWay(driving, nullptr, state, rig.arms());
  ASSERT_EQ(in_the_way.size(), 1u);
  EXPECT_EQ(in_the_way[0]->name, "left");
}

// Before a base motion is tried again, the arms in the way go home, except the next step's
// arm while it holds its object (it carries it on); empty, it goes home too.
TEST(PickPlaceOperators, TheNextStepsArmStaysOnlyWhileItHoldsSomething) {
  TwoArmTable t;
  const ArmInfo* left = t.left;
  const ArmInfo* right = t.right;
  GeometricState& state = t.state;
  ASSERT_NE(left, nullptr);
  ASSERT_NE(right, nullptr);
  const std::vector<const ArmInfo*> both = {left, right};
  auto names = [](const std::vector<const ArmInfo*>& arms) {
    std::string out;
    for (const ArmInfo* arm : arms) out += arm->name + " ";
    return out;
  };
  EXPECT_EQ(names(detail::armsToClear(both, left, state)), "left right ");  // left holds nothing
  EXPECT_EQ(names(detail::armsToClear(both, nullptr, state)), "left right ");
  state.scene.attach("can1", left->tip_link, Pose::Identity());
  EXPECT_EQ(names(detail::armsToClear(both, left, state)), "right ");
  EXPECT_EQ(names(detail::armsToClear(both, right, state)), "left right ");
}

// An idle arm whose home posture is itself in the way tucks, when the domain tucks arms
// for base motion (base_motion_arms), and the operator is tried once more from there.
TEST(PickPlaceOperators, AnIdleArmInTheWayAtHomeTucksWhenTheDomainTucksArms) {
  TwoArmTable t;
  ASSERT_NE(t.left, nullptr);
  ASSERT_NE(t.right, nullptr);
  const JointGroup& left_group = t.rig.robot()->group("left_arm");
  RobotState tucked = t.state.robot;
  for (const auto& [variable, value] : t.rig.robot()->groupState("left_arm", "tucked_apart"))
    tucked.setPosition(variable, value);
  const Eigen::VectorXd tuck = tucked.groupPositions(left_group);
  // A right-arm operator that meets the left forearm unless the left arm is tucked.
  class BlockedByTheLeftArm final : public ManipulationPlan::Operator {
   public:
    BlockedByTheLeftArm(const ArmInfo* right, const JointGroup& left, Eigen::VectorXd tuck)
        : Operator("reach", {}), right_(right), left_(left), tuck_(std::move(tuck)) {}
    bool feasible(int, const std::vector<PlanParameter>&, const GeometricState&,
                  ManipulationResources&, std::map<std::string, std::string>&) override {
      return true;
    }
    OperatorResult apply(const GeometricState& start, const std::vector<PlanParameter>&,
                         ManipulationResources&, std::map<std::string, std::string>&) override {
      ++calls;
      OperatorResult out{{}, start, {}, 0, 0.0};
      if ((start.robot.groupPositions(left_) - tuck_).cwiseAbs().maxCoeff() > 1e-6) {
        out.outcome.kind = StepOutcome::Kind::MotionFailure;
        out.outcome.collisions.contacts.push_back({"r_gripper_palm_link", "l_forearm_link"});
      }
      return out;
    }
    const ArmInfo* arm() const override { return right_; }
    int calls = 0;

   private:
    const ArmInfo* right_;
    const JointGroup& left_;
    Eigen::VectorXd tuck_;
  };
  for (const bool tucks : {false, true}) {
    ManipulationResources resources = t.rig.resources();
    if (tucks) resources.settings.tuck_states = {{"left_arm", "tucked_apart"}};
    BlockedByTheLeftArm op(t.right, left_group, tuck);
    std::map<std::string, std::string> attached;
    const OperatorResult result = detail::applyClearingIdleArms(op, t.right, nullptr, t.state,
                                                                t.state, {}, resources, attached);
    if (!tucks) {
      // The left arm is home already: nothing to try, the failure stands.
      EXPECT_FALSE(result.outcome.ok());
      EXPECT_EQ(op.calls, 1);
      EXPECT_TRUE(result.trajectories.empty());
      continue;
    }
    ASSERT_TRUE(result.outcome.ok());
    EXPECT_EQ(op.calls, 2);
    ASSERT_EQ(result.trajectories.size(), 1u);
    EXPECT_EQ(result.trajectories[0].phase, "clear");
    EXPECT_EQ(result.trajectories[0].group, "left_arm");
    EXPECT_GE(result.planner_calls, 1);
    EXPECT_LT((result.end.robot.groupPositions(left_group) - tuck).cwiseAbs().maxCoeff(), 1e-6);
  }
}

// The IK solution nearest where the arm is puts pr2_lite's left elbow at about (0.43, 0.32,
// 1.08) for this grasp of can1 from the robot's side; a fixed box there blocks the elbow,
// not the hand. Without posture retries the approach fails on it; with them another IK
// solution (the elbow swung elsewhere about the shoulder-wrist axis) passes free.
TEST(PickPlaceOperators, PostureRetriesFindAnotherIkSolutionWhenTheElbowIsInTheWay) {
  const ManipulationProblem problem = tableProblem(0.78, 0.05, [](SceneBuilder& b) {
    Pose where = Pose::Identity();
    where.translation() = Eigen::Vector3d(0.43, 0.32, 1.08);
    b.addFixed("beam", Shape::box(0.10, 0.10, 0.10), where);
  });
  const std::vector<PlanStep> grasp{step("grasp", {"left", "can1", "gp_can1_left", "bp_start"})};
  for (const int retries : {0, 5}) {
    test::OperatorRig rig(problem);
    ManipulationResources resources = rig.resources();
    resources.settings.posture_retries = retries;
    ManipulationPlan refinement(problem, grasp, rig.initial(), resources);
    const int gp = parameterNamed(refinement, "gp_can1_left");
    ASSERT_TRUE(refinement.assign(gp, valueOf({-0.1, 0.0, 0.05})));
    const StepOutcome outcome = refinement.motionPlan(0);
    if (retries == 0) {
      ASSERT_FALSE(outcome.ok());
      EXPECT_NE(outcome.detail.find("the approach collides"), std::string::npos) << outcome.detail;
      EXPECT_NE(outcome.detail.find("beam"), std::string::npos) << outcome.detail;
      EXPECT_EQ(outcome.detail.find("gripper"), std::string::npos) << outcome.detail;
      continue;
    }
    ASSERT_TRUE(outcome.ok()) << outcome.detail;
    // The elbow went elsewhere, and the hand still holds can1.
    const RobotState& robot = refinement.finalState().robot;
    const Eigen::Vector3d elbow =
        robot.linkPose(robot.model().linkIndex("l_elbow_flex_link")).translation();
    EXPECT_GT((elbow - Eigen::Vector3d(0.43, 0.32, 1.08)).norm(), 0.05) << elbow.transpose();
    EXPECT_NE(refinement.finalState().scene.attachment("can1"), nullptr);
  }
}

// A base motion whose start collides (the left hand still around the can it just put down,
// within the world's padding) cannot be mended by the base poses it owns: the failure
// blames the putdown that ended there.
TEST(PickPlaceOperators, AStepWhoseStartCollidesBlamesTheStepBeforeIt) {
  const ManipulationProblem problem = tableProblem(0.78, 0.05);
  const std::vector<PlanStep> plan{
      step("grasp", {"left", "can1", "gp_can1_left", "bp_start"}),
      step("putdown", {"left", "can1", "pd_target_left", "target", "bp_start"}),
      step("move-base", {"bp_start", "bp_can1"})};
  int blamed = 0;
  for (const double back : {0.0, 0.005}) {
    for (const double up : {0.0, 0.02}) {
      test::OperatorRig rig(problem);
      ManipulationPlan refinement(problem, plan, rig.initial(), rig.resources());
      const int gp = parameterNamed(refinement, "gp_can1_left");
      const int pd = parameterNamed(refinement, "pd_target_left");
      const int bp = parameterNamed(refinement, "bp_can1");
      ASSERT_TRUE(refinement.assign(gp, valueOf({-0.12, 0.0, 0.0})));
      // A pre-place a few mm from the place: the retreat ends with the fingers at the can.
      if (!refinement.assign(pd, valueOf({-back, 0.0, up}))) continue;
      refinement.assign(bp, valueOf({-0.50, 0.45}));
      if (!refinement.motionPlan(0).ok() || !refinement.motionPlan(1).ok()) continue;
      const StepOutcome outcome = refinement.motionPlan(2);
      if (outcome.ok()) continue;
      if (outcome.predicate != "(collision-free start)") continue;
      EXPECT_EQ(outcome.kind, StepOutcome::Kind::PreconditionViolation);
      // The putdown's parameters (its base pose is the fixed bp_start), not the base motion's.
      const std::vector<int>& named = outcome.violated_parameters;
      EXPECT_NE(std::find(named.begin(), named.end(), pd), named.end());
      EXPECT_NE(std::find(named.begin(), named.end(), gp), named.end());
      EXPECT_EQ(std::find(named.begin(), named.end(), bp), named.end());
      EXPECT_NE(outcome.detail.find("invalid_start"), std::string::npos) << outcome.detail;
      ++blamed;
    }
  }
  EXPECT_GT(blamed, 0);
}

TEST(PickPlaceOperators, UnknownActionsAndArmsAreErrors) {
  const ManipulationProblem problem = tableProblem(0.78, 0.05);
  test::OperatorRig rig(problem);
  EXPECT_THROW(
      ManipulationPlan(problem, {step("stack", {"left", "can1"})}, rig.initial(), rig.resources()),
      Error);
  EXPECT_THROW(
      ManipulationPlan(problem, {step("grasp", {"middle", "can1", "gp_can1_middle", "bp_start"})},
                       rig.initial(), rig.resources()),
      Error);
  // A parameter type without a sampler is the Pipeline's check (tests/pipeline).
}

}  // namespace
}  // namespace refinery
