// The "ompl" planner's base connections and shortcuts (plugins/ompl_motion/base_shortcut.h)
// on the mover robot (motion_fixtures.h): a base that cannot turn where it starts drives
// first and turns after, and a base path around a wall comes out short. Paths are
// re-checked densely by the other collision plugin.
#include <gtest/gtest.h>

#include <cmath>

#include "motion_fixtures.h"

namespace refinery::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

double xyLength(const std::vector<Eigen::VectorXd>& path) {
  double d = 0.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k)
    d += (path[k + 1].head<2>() - path[k].head<2>()).norm();
  return d;
}

class BaseShortcuts : public ::testing::Test {
 protected:
  void SetUp() override {
    plan_world_ = makePluginWorld("bullet", robot_.model(), "{padding: 0.01}");
    check_world_ = makePluginWorld("fcl", robot_.model());
  }
  void add(const std::string& name, double sx, double sy, double x, double y) {
    for (auto* world : {plan_world_.get(), check_world_.get()})
      world->addObject(name, boxShape(sx, sy, 1.0), at(x, y, 0.5));
  }
  MotionPlanResult plan(const std::string& yaml, const RobotState& start,
                        const Eigen::Vector3d& goal, std::uint64_t seed = 1) {
    return makeOmpl(yaml, seed)->plan({"base", start, goal}, *plan_world_, Deadline::never());
  }
  MoverRobot robot_;
  std::shared_ptr<CollisionWorld> plan_world_, check_world_;
};

// The arm stretched forward (1.35 m from the base's centre) in a corridor 1 m wide and 4 m
// long: turning
// inside it hits a wall, so the straight SE2 motion (turning while driving) is not free;
// driving out along the corridor and turning outside is.
TEST_F(BaseShortcuts, ABaseThatCannotTurnWhereItIsDrivesFirstAndTurnsAfter) {
  add("left", 4.0, 0.1, 1.0, 0.55);
  add("right", 4.0, 0.1, 1.0, -0.55);
  const RobotState start = robot_.state(0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  const Eigen::Vector3d goal(5.0, 0.0, kPi / 2);
  ASSERT_NE(firstCollision(*check_world_, start, "base", {Eigen::Vector3d::Zero(), goal}, 0.0025),
            "");

  const auto result = plan("{resolution: 0.01, base_bounds: [-3, 7, -3, 3]}", start, goal);
  ASSERT_EQ(result.status, MotionStatus::Solved) << result.message;
  EXPECT_NE(result.message.find("direct base motion (drive and turn)"), std::string::npos)
      << result.message;
  EXPECT_NEAR(xyLength(result.path), 5.0, 1e-9);
  EXPECT_LT(moverGap(result.path.back(), goal), 1e-9);
  EXPECT_EQ(firstCollision(*check_world_, start, "base", result.path, 0.0025), "");

  // Without them the planner has to search.
  const auto searched =
      plan("{resolution: 0.01, base_bounds: [-3, 7, -3, 3], base_shortcuts: false}", start, goal);
  ASSERT_EQ(searched.status, MotionStatus::Solved) << searched.message;
  EXPECT_EQ(searched.message.find("direct"), std::string::npos) << searched.message;
}

// Around a wall 2 m long: the shortest way passes its end (about 4.1 m for a 3 m move).
// Whatever detour the search took in the 6 m square, the shortcuts bring it near that.
TEST_F(BaseShortcuts, ABasePathAroundAWallComesOutShort) {
  add("wall", 0.2, 2.0, 0.0, 0.0);
  const RobotState start = robot_.state(-1.5, 0.0, 0.0, 0.0, 2.5, 0.0);
  const Eigen::Vector3d goal(1.5, 0.0, 1.0);
  double with = 0.0, without = 0.0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    for (const bool shortcuts : {true, false}) {
      const auto result = plan(std::string("{resolution: 0.01, base_bounds: [-3, 3, -3, 3], ") +
                                   "base_shortcuts: " + (shortcuts ? "true" : "false") + "}",
                               start, goal, seed);
      ASSERT_EQ(result.status, MotionStatus::Solved) << result.message;
      EXPECT_EQ(firstCollision(*check_world_, start, "base", result.path, 0.0025), "");
      (shortcuts ? with : without) += xyLength(result.path);
      // Seeded, so this holds every run; without the shortcuts seeds 1 and 8 drive 5.1-5.7 m.
      if (shortcuts) {
        EXPECT_LT(xyLength(result.path), 5.0) << "seed " << seed;
      }
    }
  }
  // In all (measured: 35.6 m with them, 39.4 m without).
  EXPECT_LT(with, 0.95 * without);
}

}  // namespace
}  // namespace refinery::test
