// The "ompl" motion planner on a small mobile arm: arm and SE2 base motions around
// obstacles, re-checked densely by the OTHER collision plugin; the failure statuses;
// reproducibility under the seed; every supported planner. (Its strict settings:
// ompl_settings_test.cpp.)
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "motion_fixtures.h"

namespace refinery::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct PluginPair {
  std::string plan_with;
  std::string check_with;
};
std::string pairName(const ::testing::TestParamInfo<PluginPair>& info) {
  return info.param.plan_with + "_checked_by_" + info.param.check_with;
}

// The arm swings from one side of a post to the other: with the elbow straight it would
// sweep through the post (1 m out), so it has to fold.
class ArmAroundPost : public ::testing::TestWithParam<PluginPair> {
 protected:
  void SetUp() override {
    // Planning pads the links by 1 cm, so that states between the checked ones (at most
    // ~1.5 cm of motion apart) cannot reach into the unpadded obstacle either.
    plan_world_ = makePluginWorld(GetParam().plan_with, robot_.model(), "{padding: 0.01}");
    check_world_ = makePluginWorld(GetParam().check_with, robot_.model());
    for (auto* world : {plan_world_.get(), check_world_.get()})
      world->addObject("post", boxShape(0.1, 0.1, 1.0), at(0.8, 0.0, 0.5));
  }
  MoverRobot robot_;
  std::shared_ptr<CollisionWorld> plan_world_, check_world_;
};

TEST_P(ArmAroundPost, SolvedPathRunsFromStartToGoalAndIsCollisionFreeInTheOtherPlugin) {
  const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  const Eigen::Vector3d goal(1.2, 0.0, 0.0);
  // The problem is not trivial: the straight joint-space line hits the post.
  ASSERT_NE(firstCollision(*check_world_, start, "arm",
                           {start.groupPositions(start.model().group("arm")), goal}, 0.0025),
            "");

  auto planner = makeOmpl("{resolution: 0.01, time_limit: 5}");
  const MotionPlanResult result =
      planner->plan({"arm", start, goal}, *plan_world_, Deadline::never());
  ASSERT_EQ(result.status, MotionStatus::Solved) << result.message;
  ASSERT_GE(result.path.size(), 2u);
  EXPECT_TRUE(result.path.front().isApprox(Eigen::Vector3d(-1.2, 0.0, 0.0), 1e-12));
  EXPECT_LT(moverGap(result.path.back(), goal), 1e-9);
  EXPECT_GT(result.states_checked, 0u);
  EXPECT_GT(result.planning_time_s, 0.0);
  EXPECT_EQ(firstCollision(*check_world_, start, "arm", result.path, 0.0025), "");
  for (const auto& q : result.path) {
    EXPECT_LE(std::abs(q[0]), 3.0);
    EXPECT_LE(std::abs(q[1]), 2.5);
  }
}

// The base drives around a wall 2 m long between start and goal, turning on the way.
TEST_P(ArmAroundPost, BaseDrivesAroundAWallInSE2) {
  for (auto* world : {plan_world_.get(), check_world_.get()}) {
    world->removeObject("post");
    world->addObject("wall", boxShape(0.2, 2.0, 1.0), at(0.0, 0.0, 0.5));
  }
  const RobotState start = robot_.state(-1.5, 0.0, 0.0, 0.0, 2.5, 0.0);
  const Eigen::Vector3d goal(1.5, 0.0, 1.0);
  ASSERT_NE(
      firstCollision(*check_world_, start, "base", {Eigen::Vector3d(-1.5, 0, 0), goal}, 0.0025),
      "");

  auto planner = makeOmpl("{resolution: 0.01, time_limit: 5, base_bounds: [-3, 3, -3, 3]}");
  const MotionPlanResult result =
      planner->plan({"base", start, goal}, *plan_world_, Deadline::never());
  ASSERT_EQ(result.status, MotionStatus::Solved) << result.message;
  EXPECT_TRUE(result.path.front().isApprox(Eigen::Vector3d(-1.5, 0.0, 0.0), 1e-12));
  EXPECT_LT(moverGap(result.path.back(), goal), 1e-9);
  EXPECT_NE(result.message.find("SE2(x=world_joint/x, y=world_joint/y, theta=world_joint/theta)"),
            std::string::npos)
      << result.message;
  EXPECT_EQ(firstCollision(*check_world_, start, "base", result.path, 0.0025), "");
  bool went_around = false;
  for (const auto& q : result.path) {
    EXPECT_GE(q[0], -3.0);
    EXPECT_LE(q[0], 3.0);
    EXPECT_GE(q[1], -3.0);
    EXPECT_LE(q[1], 3.0);
    went_around = went_around || std::abs(q[1]) > 1.0;
  }
  EXPECT_TRUE(went_around);
}

// A straight base drive that cuts a low block's corner by 1.3 mm. With the 4 mm padding the
// colliding stretch is 15 mm long and falls between two states checked 2 cm apart, so at
// the default step the direct motion counts as free; `base_resolution: 0.008` (no step
// longer than twice the padding) finds it, and the planner goes around.
TEST_P(ArmAroundPost, ABaseStepOfTwiceThePaddingFindsACutCorner) {
  // Planned with the TAMP configs' 4 mm padding, not the fixture's 1 cm.
  plan_world_ = makePluginWorld(GetParam().plan_with, robot_.model(), "{padding: 0.004}");
  check_world_->removeObject("post");
  for (auto* world : {plan_world_.get(), check_world_.get()})
    world->addObject("block", boxShape(0.2, 0.2, 0.15), at(0.0, 0.0, 0.075));
  // The mover's 0.4 m base box against the 0.2 m block: in collision where |x|, |y| < 0.3.
  // The drive runs along x + y = 0.6 - s, crossing the corner (0.3, 0.3) 1.3 mm deep.
  const double s = 0.0026;
  const RobotState start = robot_.state(0.9, -0.3 - s, 0.0, 0.0, 2.5, 0.0);
  const Eigen::Vector3d from(0.9, -0.3 - s, 0.0);
  const Eigen::Vector3d goal(-0.3, 0.9 - s, 0.0);
  ASSERT_NE(firstCollision(*check_world_, start, "base", {from, goal}, 0.0005), "");

  const std::string bounds = "base_bounds: [-3, 3, -3, 3], time_limit: 5";
  const MotionPlanResult coarse =
      makeOmpl("{" + bounds + "}")->plan({"base", start, goal}, *plan_world_, Deadline::never());
  ASSERT_EQ(coarse.status, MotionStatus::Solved) << coarse.message;
  EXPECT_EQ(coarse.path.size(), 2u) << coarse.message;  // the direct motion
  EXPECT_NE(firstCollision(*check_world_, start, "base", coarse.path, 0.0005), "");

  const MotionPlanResult fine = makeOmpl("{" + bounds + ", base_resolution: 0.008}")
                                    ->plan({"base", start, goal}, *plan_world_, Deadline::never());
  ASSERT_EQ(fine.status, MotionStatus::Solved) << fine.message;
  EXPECT_GT(fine.path.size(), 2u) << fine.message;
  EXPECT_EQ(firstCollision(*check_world_, start, "base", fine.path, 0.0005), "");
}

INSTANTIATE_TEST_SUITE_P(OtherPlugin, ArmAroundPost,
                         ::testing::Values(PluginPair{"bullet", "fcl"},
                                           PluginPair{"fcl", "bullet"}),
                         pairName);

class OmplPlanner : public ::testing::Test {
 protected:
  void SetUp() override {
    world_ = makePluginWorld("bullet", robot_.model());
    world_->addObject("post", boxShape(0.1, 0.1, 1.0), at(0.8, 0.0, 0.5));
  }
  MotionPlanResult plan(const std::string& yaml, const RobotState& start,
                        const Eigen::VectorXd& goal, const std::string& group = "arm",
                        std::uint64_t seed = 1) {
    auto planner = makeOmpl(yaml, seed);
    return planner->plan({group, start, goal}, *world_, Deadline::never());
  }
  /// A closed room around (2, 0) in place of the post: a goal inside is free, but no path
  /// leads in.
  void replacePostWithClosedRoom() {
    world_->removeObject("post");
    const auto wall = [](double sx, double sy, double x, double y) {
      return PlacedShape{Shape::box(sx, sy, 1.0), at(x, y, 0.0)};
    };
    world_->addObject("room",
                      {wall(2.2, 0.1, 0.0, 1.05), wall(2.2, 0.1, 0.0, -1.05),
                       wall(0.1, 2.0, 1.05, 0.0), wall(0.1, 2.0, -1.05, 0.0)},
                      at(2.0, 0.0, 0.5));
  }
  MoverRobot robot_;
  std::shared_ptr<CollisionWorld> world_;
};

TEST_F(OmplPlanner, DefaultBaseBoundsAreABoxAroundStartAndGoal) {
  world_->removeObject("post");
  world_->addObject("wall", boxShape(0.2, 2.0, 1.0), at(0.0, 0.0, 0.5));
  const RobotState start = robot_.state(-1.5, 0.0, 0.0, 0.0, 2.5, 0.0);
  const Eigen::Vector3d goal(1.5, 0.0, 0.0);
  // 0.5 m around start and goal leaves y in [-0.5, 0.5]: the wall closes that box.
  const auto boxed = plan("{time_limit: 0.3, base_margin: 0.5}", start, goal, "base");
  EXPECT_TRUE(boxed.status == MotionStatus::Timeout || boxed.status == MotionStatus::NoSolution)
      << toString(boxed.status);
  // 2.5 m leaves room around the wall's ends, and the path stays in that box.
  const auto open = plan("{time_limit: 5, base_margin: 2.5}", start, goal, "base");
  ASSERT_EQ(open.status, MotionStatus::Solved) << open.message;
  for (const auto& q : open.path) {
    EXPECT_LE(std::abs(q[1]), 2.5);
    EXPECT_GE(q[0], -4.0);
    EXPECT_LE(q[0], 4.0);
  }
}

TEST_F(OmplPlanner, ContinuousWristTakesTheShortWayRound) {
  world_->removeObject("post");
  const RobotState start = robot_.state(0, 0, 0, 0.5, 0.0, 3.0);
  const auto result = plan("{}", start, Eigen::Vector3d(0.5, 0.0, -3.0));
  ASSERT_EQ(result.status, MotionStatus::Solved) << result.message;
  EXPECT_DOUBLE_EQ(result.path.front()[2], 3.0);
  for (const auto& q : result.path) {
    // Through pi (0.28 rad away), not back through 0 (6 rad).
    EXPECT_GE(q[2], 3.0 - 1e-9);
    EXPECT_LE(q[2], 2.0 * kPi - 3.0 + 1e-9);
  }
  EXPECT_NEAR(result.path.back()[2], 2.0 * kPi - 3.0, 1e-9);
}

// A free straight motion is taken as it is; without direct_first the planner searches.
TEST_F(OmplPlanner, AFreeStraightMotionSkipsTheSearch) {
  const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  const Eigen::Vector3d goal(-1.0, 0.3, 0.5);
  const auto direct = plan("{}", start, goal);
  ASSERT_EQ(direct.status, MotionStatus::Solved) << direct.message;
  EXPECT_NE(direct.message.find("direct motion"), std::string::npos) << direct.message;
  ASSERT_EQ(direct.path.size(), 2u);
  EXPECT_LT(moverGap(direct.path.back(), goal), 1e-9);
  const auto searched = plan("{direct_first: false, simplify: false}", start, goal);
  ASSERT_EQ(searched.status, MotionStatus::Solved) << searched.message;
  EXPECT_NE(searched.message.find("RRTConnect"), std::string::npos) << searched.message;
  EXPECT_LT(direct.states_checked, searched.states_checked);
}

TEST_F(OmplPlanner, InvalidStartNamesTheCollidingPair) {
  const RobotState start = robot_.state(0, 0, 0, 0.0, 0.0, 0.0);  // l1/l2 through the post
  const auto result = plan("{}", start, Eigen::Vector3d(1.2, 0.0, 0.0));
  EXPECT_EQ(result.status, MotionStatus::InvalidStart);
  EXPECT_TRUE(result.collisions.involves("post"));
  EXPECT_NE(result.message.find("post"), std::string::npos) << result.message;
  EXPECT_TRUE(result.path.empty());
}

TEST_F(OmplPlanner, InvalidGoalNamesTheCollidingPair) {
  const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  const auto result = plan("{}", start, Eigen::Vector3d(0.0, 0.0, 0.0));
  EXPECT_EQ(result.status, MotionStatus::InvalidGoal);
  ASSERT_FALSE(result.collisions.contacts.empty());
  EXPECT_TRUE(result.collisions.involves("post"));
  EXPECT_NE(result.message.find("goal"), std::string::npos) << result.message;
}

TEST_F(OmplPlanner, GoalOutsideTheJointLimitsOrOfTheWrongSizeIsInvalidGoal) {
  const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  const auto beyond = plan("{}", start, Eigen::Vector3d(-1.2, 2.7, 0.0));
  EXPECT_EQ(beyond.status, MotionStatus::InvalidGoal);
  EXPECT_NE(beyond.message.find("'j2'"), std::string::npos) << beyond.message;
  EXPECT_TRUE(beyond.collisions.contacts.empty());
  const auto short_goal = plan("{}", start, Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(short_goal.status, MotionStatus::InvalidGoal);
  EXPECT_NE(short_goal.message.find("3 variables"), std::string::npos) << short_goal.message;
}

TEST_F(OmplPlanner, StartOutsideTheBaseBoundsIsInvalidStart) {
  const RobotState start = robot_.state(5.0, 0.0, 0.0, 0.0, 2.5, 0.0);
  const auto result =
      plan("{base_bounds: [-3, 3, -3, 3]}", start, Eigen::Vector3d(1, 1, 0), "base");
  EXPECT_EQ(result.status, MotionStatus::InvalidStart);
  EXPECT_NE(result.message.find("world_joint/x"), std::string::npos) << result.message;
}

TEST_F(OmplPlanner, UnknownGroupIsAnErrorStatusNotAnException) {
  const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  const auto result = plan("{}", start, Eigen::Vector3d(1.2, 0.0, 0.0), "left_arm");
  EXPECT_EQ(result.status, MotionStatus::Error);
  EXPECT_NE(result.message.find("left_arm"), std::string::npos) << result.message;
}

// A world whose collision checks fail: the planner reports Error with the reason.
class BrokenWorld final : public CollisionWorld {
 public:
  void setRobotState(const RobotState&) override { throw std::runtime_error("backend is broken"); }
  void addObject(const std::string&, const std::vector<PlacedShape>&, const Pose&) override {}
  void removeObject(const std::string&) override {}
  bool hasObject(const std::string&) const override { return false; }
  void setObjectPose(const std::string&, const Pose&) override {}
  Pose objectPose(const std::string&) const override { return Pose::Identity(); }
  void attachObject(const std::string&, const std::string&, const Pose&) override {}
  void detachObject(const std::string&) override {}
  void setCollisionAllowed(const std::string&, const std::string&, bool) override {}
  bool inCollision(CollisionReport*) override { return false; }
  double distance(const std::string&, const std::string&) override { return 1.0; }
  std::unique_ptr<CollisionWorld> clone() const override { return std::make_unique<BrokenWorld>(); }
};

TEST_F(OmplPlanner, ExceptionsBecomeTheErrorStatus) {
  BrokenWorld broken;
  auto planner = makeOmpl();
  const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  const auto result =
      planner->plan({"arm", start, Eigen::Vector3d(1.2, 0, 0)}, broken, Deadline::never());
  EXPECT_EQ(result.status, MotionStatus::Error);
  EXPECT_NE(result.message.find("backend is broken"), std::string::npos) << result.message;
}

// A world that answers like `inner` for its first `honest` checks and then reports a
// collision for every state: with a seeded planner it can fail exactly the last check.
class TurningWorld final : public CollisionWorld {
 public:
  TurningWorld(CollisionWorld& inner, std::size_t honest) : inner_(inner), honest_(honest) {}
  void setRobotState(const RobotState& state) override { inner_.setRobotState(state); }
  void addObject(const std::string& n, const std::vector<PlacedShape>& s, const Pose& p) override {
    inner_.addObject(n, s, p);
  }
  void removeObject(const std::string& n) override { inner_.removeObject(n); }
  bool hasObject(const std::string& n) const override { return inner_.hasObject(n); }
  void setObjectPose(const std::string& n, const Pose& p) override { inner_.setObjectPose(n, p); }
  Pose objectPose(const std::string& n) const override { return inner_.objectPose(n); }
  void attachObject(const std::string& o, const std::string& l, const Pose& p) override {
    inner_.attachObject(o, l, p);
  }
  void detachObject(const std::string& o) override { inner_.detachObject(o); }
  void setCollisionAllowed(const std::string& a, const std::string& b, bool allowed) override {
    inner_.setCollisionAllowed(a, b, allowed);
  }
  bool inCollision(CollisionReport* report) override {
    if (++calls_ <= honest_) return inner_.inCollision(report);
    if (report != nullptr) report->contacts = {Contact{"l1", "ghost"}};
    return true;
  }
  double distance(const std::string& a, const std::string& b) override {
    return inner_.distance(a, b);
  }
  std::unique_ptr<CollisionWorld> clone() const override { return inner_.clone(); }

 private:
  CollisionWorld& inner_;
  std::size_t honest_;
  std::size_t calls_ = 0;
};

TEST_F(OmplPlanner, APathThatFailsReValidationIsNoSolution) {
  const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  const MotionRequest request{"arm", start, Eigen::Vector3d(1.2, 0.0, 0.0)};
  // One pass: the search checks at the final resolution, so there is no second search.
  const std::string settings = "{simplify: false, search_resolution: 0.02}";
  const auto honest = makeOmpl(settings, 3)->plan(request, *world_, Deadline::never());
  ASSERT_TRUE(honest.solved()) << honest.message;
  // The same seeded run, but the very last check (the path's re-validation) now collides.
  TurningWorld turning(*world_, honest.states_checked - 1);
  const auto failed = makeOmpl(settings, 3)->plan(request, turning, Deadline::never());
  EXPECT_EQ(failed.status, MotionStatus::NoSolution);
  EXPECT_NE(failed.message.find("re-validation"), std::string::npos) << failed.message;
  EXPECT_TRUE(failed.path.empty());
  EXPECT_EQ(failed.states_checked, honest.states_checked);
}

// A coarse search whose path fails the final check is not the answer: the plugin searches
// again at `resolution`, and says so when that fails too.
TEST_F(OmplPlanner, ACoarsePathThatFailsReValidationIsSearchedForAgainAtTheResolution) {
  const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  const MotionRequest request{"arm", start, Eigen::Vector3d(1.2, 0.0, 0.0)};
  const std::string settings = "{simplify: false, search_resolution: 0.1}";
  const auto honest = makeOmpl(settings, 3)->plan(request, *world_, Deadline::never());
  ASSERT_TRUE(honest.solved()) << honest.message;
  TurningWorld turning(*world_, honest.states_checked - 1);
  const auto failed = makeOmpl(settings, 3)->plan(request, turning, Deadline::never());
  EXPECT_EQ(failed.status, MotionStatus::NoSolution);
  EXPECT_NE(failed.message.find("searched again at resolution after"), std::string::npos)
      << failed.message;
  EXPECT_NE(failed.message.find("re-validation"), std::string::npos) << failed.message;
  EXPECT_TRUE(failed.path.empty());
  EXPECT_GT(failed.states_checked, honest.states_checked);
}

// A search step far coarser than the post is thick steps through it; the final check at
// `resolution` must not let such a path through, whatever the search did.
TEST_F(OmplPlanner, AVeryCoarseSearchStillGivesACollisionFreePath) {
  const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  const Eigen::Vector3d goal(1.2, 0.0, 0.0);
  auto check_world = makePluginWorld("fcl", robot_.model());
  check_world->addObject("post", boxShape(0.1, 0.1, 1.0), at(0.8, 0.0, 0.5));
  int searched_again = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const auto result =
        plan("{resolution: 0.01, search_resolution: 3.0}", start, goal, "arm", seed);
    ASSERT_EQ(result.status, MotionStatus::Solved) << result.message;
    searched_again += result.message.find("searched again") != std::string::npos ? 1 : 0;
    EXPECT_EQ(firstCollision(*check_world, start, "arm", result.path, 0.0025), "")
        << result.message;
  }
  // Seeded: the same seeds step through the post every run, so the fallback is exercised.
  EXPECT_GT(searched_again, 0);
}

TEST_F(OmplPlanner, EnclosedGoalGivesNoSolutionOrTimeout) {
  replacePostWithClosedRoom();
  const RobotState start = robot_.state(-1.0, 0.0, 0.0, 0.0, 2.5, 0.0);
  const auto result = plan("{time_limit: 0.3, base_bounds: [-3, 4, -3, 3]}", start,
                           Eigen::Vector3d(2.0, 0.0, 0.0), "base");
  EXPECT_TRUE(result.status == MotionStatus::Timeout || result.status == MotionStatus::NoSolution)
      << toString(result.status) << ": " << result.message;
  EXPECT_TRUE(result.path.empty());
}

// A search ended by max_checks ends at the same check on every run: the same count and
// message, whatever the time limit behind it; the count goes over the budget only by the
// checks of the start, the goal, the straight motion and the planner's last iteration.
TEST_F(OmplPlanner, MaxChecksEndsTheSearchAtTheSameCheckEveryTime) {
  replacePostWithClosedRoom();
  const RobotState start = robot_.state(-1.0, 0.0, 0.0, 0.0, 2.5, 0.0);
  const Eigen::Vector3d goal(2.0, 0.0, 0.0);
  const auto first =
      plan("{max_checks: 3000, time_limit: 30, base_bounds: [-3, 4, -3, 3]}", start, goal, "base");
  const auto second =
      plan("{max_checks: 3000, time_limit: 60, base_bounds: [-3, 4, -3, 3]}", start, goal, "base");
  ASSERT_EQ(first.status, MotionStatus::Timeout) << first.message;
  EXPECT_NE(first.message.find("max_checks 3000 collision checks"), std::string::npos)
      << first.message;
  EXPECT_EQ(second.status, MotionStatus::Timeout) << second.message;
  EXPECT_EQ(first.states_checked, second.states_checked);
  EXPECT_GE(first.states_checked, 3000u);
  EXPECT_LT(first.states_checked, 3500u);
  EXPECT_TRUE(first.path.empty());

  // A budget that does not bite changes nothing: the same path as without one.
  const RobotState arm_start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  world_->removeObject("room");
  world_->addObject("post", boxShape(0.1, 0.1, 1.0), at(0.8, 0.0, 0.5));
  const Eigen::Vector3d arm_goal(1.2, 0.0, 0.0);
  const auto unbounded = plan("{simplify: false}", arm_start, arm_goal);
  const auto budgeted = plan("{simplify: false, max_checks: 1000000}", arm_start, arm_goal);
  ASSERT_TRUE(unbounded.solved() && budgeted.solved()) << budgeted.message;
  EXPECT_EQ(unbounded.states_checked, budgeted.states_checked);
  EXPECT_EQ(unbounded.path.size(), budgeted.path.size());
}

TEST_F(OmplPlanner, AnExpiredDeadlineIsATimeout) {
  auto planner = makeOmpl("{time_limit: 10}");
  const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  const Deadline past = Deadline::at(Deadline::Clock::now() - std::chrono::seconds(1));
  const auto result = planner->plan({"arm", start, Eigen::Vector3d(1.2, 0, 0)}, *world_, past);
  EXPECT_EQ(result.status, MotionStatus::Timeout) << result.message;
  EXPECT_NE(result.message.find("deadline"), std::string::npos) << result.message;
}

TEST_F(OmplPlanner, InterpolationSpacesTheWaypointsAtTheResolutionUpToMaxWaypoints) {
  const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  const Eigen::Vector3d goal(1.2, 0.0, 0.0);
  const auto dense =
      plan("{interpolate: true, resolution: 0.05, max_waypoints: 100000}", start, goal);
  ASSERT_EQ(dense.status, MotionStatus::Solved) << dense.message;
  double longest = 0.0;
  for (std::size_t k = 0; k + 1 < dense.path.size(); ++k)
    longest = std::max(longest, (dense.path[k + 1] - dense.path[k]).norm());
  EXPECT_LE(longest, 0.05 * 1.0001);
  EXPECT_GT(dense.path.size(), 2.4 / 0.05);

  const auto capped = plan("{interpolate: true, resolution: 0.05, max_waypoints: 12}", start, goal);
  ASSERT_EQ(capped.status, MotionStatus::Solved) << capped.message;
  EXPECT_LE(capped.path.size(), 12u);
  EXPECT_LT(moverGap(capped.path.back(), goal), 1e-9);
}

// --- reproducibility --------------------------------------------------------------------

bool samePath(const MotionPlanResult& a, const MotionPlanResult& b) {
  if (a.path.size() != b.path.size()) return false;
  for (std::size_t k = 0; k < a.path.size(); ++k)
    if (a.path[k] != b.path[k]) return false;  // bit for bit
  return true;
}

// Same settings and seed: the same paths (bit for bit) and the same number of checks, call
// for call; successive calls and other seeds explore differently.
TEST_F(OmplPlanner, SameSeedSamePathsCallForCall) {
  for (const char* yaml : {"{simplify: false}", "{simplify: true, simplify_time: 5}",
                           "{smooth: true, simplify_time: 5}"}) {
    SCOPED_TRACE(yaml);
    const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
    const MotionRequest request{"arm", start, Eigen::Vector3d(1.2, 0.0, 0.0)};
    auto a = makeOmpl(yaml, 7);
    auto b = makeOmpl(yaml, 7);
    auto c = makeOmpl(yaml, 8);
    const auto a1 = a->plan(request, *world_, Deadline::never());
    const auto a2 = a->plan(request, *world_, Deadline::never());
    const auto b1 = b->plan(request, *world_, Deadline::never());
    const auto b2 = b->plan(request, *world_, Deadline::never());
    const auto c1 = c->plan(request, *world_, Deadline::never());
    for (const auto* r : {&a1, &a2, &b1, &b2, &c1}) ASSERT_TRUE(r->solved()) << r->message;
    EXPECT_TRUE(samePath(a1, b1));
    EXPECT_TRUE(samePath(a2, b2));
    EXPECT_EQ(a1.states_checked, b1.states_checked);
    EXPECT_EQ(a2.states_checked, b2.states_checked);
    EXPECT_FALSE(samePath(a1, a2));
    EXPECT_FALSE(samePath(a1, c1));
  }
}

// The `seed` key overrides the run's seed.
TEST_F(OmplPlanner, TheSeedKeyOverridesTheRunSeed) {
  const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  const MotionRequest request{"arm", start, Eigen::Vector3d(1.2, 0.0, 0.0)};
  const auto from_key =
      makeOmpl("{simplify: false, seed: 7}", 99)->plan(request, *world_, Deadline::never());
  const auto from_run = makeOmpl("{simplify: false}", 7)->plan(request, *world_, Deadline::never());
  ASSERT_TRUE(from_key.solved() && from_run.solved());
  EXPECT_TRUE(samePath(from_key, from_run));
}

// Bullet and FCL answer the mover's queries alike, so one seed gives one path with either.
TEST_F(OmplPlanner, SameSeedSamePathWithEitherCollisionPlugin) {
  auto fcl_world = makePluginWorld("fcl", robot_.model());
  fcl_world->addObject("post", boxShape(0.1, 0.1, 1.0), at(0.8, 0.0, 0.5));
  const RobotState start = robot_.state(0, 0, 0, -1.2, 0.0, 0.0);
  const MotionRequest request{"arm", start, Eigen::Vector3d(1.2, 0.0, 0.0)};
  const auto with_bullet =
      makeOmpl("{simplify_time: 5}", 5)->plan(request, *world_, Deadline::never());
  const auto with_fcl =
      makeOmpl("{simplify_time: 5}", 5)->plan(request, *fcl_world, Deadline::never());
  ASSERT_TRUE(with_bullet.solved() && with_fcl.solved());
  EXPECT_TRUE(samePath(with_bullet, with_fcl));
  EXPECT_EQ(with_bullet.states_checked, with_fcl.states_checked);
}

// --- every supported planner ----------------------------------------------------------------

class EveryPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPlanner, SolvesAnArmMotionPastAnObstacle) {
  MoverRobot robot;
  auto world = makePluginWorld("fcl", robot.model(), "{padding: 0.01}");
  auto check = makePluginWorld("bullet", robot.model());
  for (auto* w : {world.get(), check.get()})
    w->addObject("post", boxShape(0.1, 0.1, 1.0), at(1.05, 0.0, 0.5));
  const bool optimizing = GetParam().find("star") != std::string::npos;
  auto planner = makeOmpl("{planner: " + GetParam() +
                          ", resolution: 0.01, time_limit: " + (optimizing ? "1" : "5") + "}");
  const RobotState start = robot.state(0, 0, 0, -1.0, 0.0, 0.0);
  const auto result =
      planner->plan({"arm", start, Eigen::Vector3d(1.0, 0.0, 0.0)}, *world, Deadline::never());
  ASSERT_EQ(result.status, MotionStatus::Solved) << result.message;
  EXPECT_EQ(firstCollision(*check, start, "arm", result.path, 0.0025), "");
}

INSTANTIATE_TEST_SUITE_P(Supported, EveryPlanner,
                         ::testing::Values("RRTConnect", "RRT", "RRTstar", "BiTRRT", "TRRT",
                                           "LazyRRT", "BiEST", "EST", "PRM", "PRMstar", "LazyPRM",
                                           "LazyPRMstar"));

}  // namespace
}  // namespace refinery::test
