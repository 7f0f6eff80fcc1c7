// The scenario generators of the paper's Section VI and problemFromConfig.
#include <gtest/gtest.h>

#include <set>

#include <cmath>
#include <string>

#include "manipulation/arm_reach.h"
#include "manipulation/scenarios.h"
#include "manipulation/symbols.h"
#include "pick_place_fixture.h"
#include "refinery/error.h"
#include "test_support.h"

namespace refinery {
namespace {

Eigen::Vector2d xy(const Pose& pose) {
  return pose.translation().head<2>();
}

/// Every body and region of a scene as one string of names and poses, to compare scenes.
std::string describe(const Scene& scene) {
  std::string out;
  for (const auto& body : scene.bodies()) {
    const Eigen::Vector3d p = body.pose.translation();
    out += body.name + " " + toString(body.kind) + " " + std::to_string(p.x()) + " " +
           std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
  }
  for (const auto& region : scene.regions()) {
    const Eigen::Vector3d p = region.pose.translation();
    out += region.name + " " + std::to_string(p.x()) + " " + std::to_string(p.y()) + "\n";
  }
  return out;
}

TEST(Scenarios, SameScenarioAndSeedGiveTheSameScene) {
  for (int number = 1; number <= 5; ++number) {
    const auto a = generateScenario(paperScenario(number, 17));
    const auto b = generateScenario(paperScenario(number, 17));
    EXPECT_EQ(describe(*a.scene), describe(*b.scene)) << "scenario " << number;
    EXPECT_EQ(a.description, b.description);
  }
}

TEST(Scenarios, DifferentSeedsGiveDifferentScenes) {
  for (int number = 1; number <= 5; ++number) {
    const auto a = generateScenario(paperScenario(number, 1));
    const auto b = generateScenario(paperScenario(number, 2));
    EXPECT_NE(describe(*a.scene), describe(*b.scene)) << "scenario " << number;
    EXPECT_NE(xy(a.scene->body("can1").pose), xy(b.scene->body("can1").pose));
  }
}

TEST(Scenarios, ObstructionsLieInTheRingAroundTheTargetAndOnTheTable) {
  const PaperTableLayout layout;
  const ScenarioSpec defaults;
  for (int number = 1; number <= 5; ++number) {
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
      const auto problem = generateScenario(paperScenario(number, seed));
      const Scene& scene = *problem.scene;
      const auto movable = scene.bodyNames(BodyKind::Movable);
      const int expected = number <= 3 ? number : 1;
      ASSERT_EQ(movable.size(), static_cast<std::size_t>(expected + 1));
      EXPECT_EQ(movable.front(), "can1");
      const Eigen::Vector2d target = xy(scene.body("can1").pose);
      for (const auto& name : movable) {
        const Eigen::Vector2d p = xy(scene.body(name).pose);
        EXPECT_GE(p.x(), layout.table_x - layout.table_depth / 2) << name << " seed " << seed;
        EXPECT_LE(p.x(), layout.table_x + layout.table_depth / 2) << name << " seed " << seed;
        EXPECT_LE(std::abs(p.y()), layout.table_width / 2) << name << " seed " << seed;
        // Standing on the top (frame at half the can's height above it).
        EXPECT_NEAR(scene.body(name).pose.translation().z(),
                    layout.table_legs + layout.table_thickness + layout.can_height / 2, 1e-9);
        if (name == "can1") continue;
        const double r = (p - target).norm();
        EXPECT_GE(r, defaults.ring_inner - 1e-9) << name << " seed " << seed;
        EXPECT_LE(r, defaults.ring_outer + 1e-9) << name << " seed " << seed;
      }
      EXPECT_EQ(problem.stash_regions.size(), static_cast<std::size_t>(expected));
      EXPECT_EQ(problem.goal.front().object, "can1");
      EXPECT_NE(scene.findRegion(problem.goal.front().region), nullptr);
    }
  }
}

/// The angle of a post's offset from the goal's centre, folded into [-45°, 45°) (the cross
/// of four posts repeats every 90°).
double crossTurn(const Eigen::Vector2d& offset) {
  double a = std::atan2(offset.y(), offset.x()) * 180.0 / M_PI;
  while (a >= 45.0) a -= 90.0;
  while (a < -45.0) a += 90.0;
  return a;
}

// Four posts at right angles, 14 cm from the putdown square's centre, the cross turned by the
// same angle within ±45°, a different one per environment.
TEST(Scenarios, ScenarioFourHasFourPostsAtRightAnglesAroundThePutdown) {
  double smallest = 90.0;
  double largest = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto problem = generateScenario(paperScenario(4, seed));
    const Scene& scene = *problem.scene;
    const Eigen::Vector2d goal = xy(scene.region(problem.goal.front().region).pose);
    const auto posts = scene.bodyNames(BodyKind::Fixed);
    ASSERT_EQ(posts.size(), 4u);
    const double turn = crossTurn(xy(scene.body(posts[0]).pose) - goal);
    for (std::size_t k = 0; k < posts.size(); ++k) {
      const Eigen::Vector2d offset = xy(scene.body(posts[k]).pose) - goal;
      EXPECT_NEAR(offset.norm(), 0.14, 1e-9) << posts[k];
      EXPECT_NEAR(crossTurn(offset), turn, 1e-6) << posts[k];
      // The k-th post is k quarter turns on from the first.
      const Eigen::Vector2d first = xy(scene.body(posts[0]).pose) - goal;
      const double quarter =
          std::atan2(first.x() * offset.y() - first.y() * offset.x(), first.dot(offset)) * 180.0 /
          M_PI;
      EXPECT_NEAR(std::remainder(quarter - 90.0 * static_cast<double>(k), 360.0), 0.0, 1e-6)
          << posts[k];
    }
    smallest = std::min(smallest, std::abs(turn));
    largest = std::max(largest, std::abs(turn));
    // The other scenarios have none.
    EXPECT_TRUE(generateScenario(paperScenario(1, seed)).scene->bodyNames(BodyKind::Fixed).empty());
  }
  EXPECT_LT(smallest, 10.0);  // nearly cardinal in some environments,
  EXPECT_GT(largest, 35.0);   // nearly diagonal in others
}

// `post_turn: 0` (the generic scenario's default) puts the posts exactly on the axes.
TEST(Scenarios, UnturnedPostsStandInTheCardinalDirections) {
  const auto problem = problemFromConfig(
      YAML::Load("{scenario: obstructed_pick_place, cardinal_posts: true, post_offset: 0.12}"),
      "run.yaml", ".", 3);
  const Scene& scene = *problem.scene;
  const Eigen::Vector2d goal = xy(scene.region(problem.goal.front().region).pose);
  for (const auto& name : scene.bodyNames(BodyKind::Fixed)) {
    const Eigen::Vector2d offset = xy(scene.body(name).pose) - goal;
    EXPECT_NEAR(std::min(std::abs(offset.x()), std::abs(offset.y())), 0.0, 1e-9) << name;
    EXPECT_NEAR(offset.norm(), 0.12, 1e-9) << name;
  }
  EXPECT_EQ(scene.bodyNames(BodyKind::Fixed).size(), 4u);
}

TEST(Scenarios, ScenarioFiveStartsTheRobotOutOfReach) {
  const PaperTableLayout layout;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    // (That this moves the base is reach's to decide: reach_test.cpp.)
    const auto five = generateScenario(paperScenario(5, seed));
    ASSERT_TRUE(five.scene->robotInit().base.has_value());
    const Eigen::Vector3d base = *five.scene->robotInit().base;
    // The table's near edge is more than 1.2 m away (a PR2 arm reaches under 1 m from
    // its shoulder), and the target can further still.
    const double near_edge = layout.table_x - layout.table_depth / 2;
    EXPECT_GT(near_edge - base.x(), 1.2);
    EXPECT_GT((xy(five.scene->body("can1").pose) - base.head<2>()).norm(), 1.3);

    const auto one = generateScenario(paperScenario(1, seed));
    ASSERT_TRUE(one.scene->robotInit().base.has_value());
    EXPECT_LT(near_edge - one.scene->robotInit().base->x(), 0.8);
  }
}

TEST(Scenarios, BadSpecsAreConfigErrors) {
  ScenarioSpec four;
  four.obstructions = 4;
  EXPECT_THROW(generateScenario(four), ConfigError);
  ScenarioSpec negative;
  negative.obstructions = -1;
  EXPECT_THROW(generateScenario(negative), ConfigError);
  ScenarioSpec ring;
  ring.ring_inner = 0.3;
  ring.ring_outer = 0.2;
  EXPECT_THROW(generateScenario(ring), ConfigError);
  EXPECT_THROW(paperScenario(6, 1), ConfigError);
  EXPECT_THROW(paperScenario(0, 1), ConfigError);
  EXPECT_NO_THROW(paperScenario(5, 1));
}

/// problemFromConfig's message for `yaml` (empty when it does not throw ConfigError).
std::string problemError(const std::string& yaml) {
  try {
    problemFromConfig(YAML::Load(yaml), "run.yaml", ".", 1);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ProblemFromConfig, ReadsScenariosWithTheRunSeedAsDefault) {
  const auto a = problemFromConfig(YAML::Load("{scenario: paper, number: 3}"), "run.yaml", ".", 9);
  EXPECT_EQ(describe(*a.scene), describe(*generateScenario(paperScenario(3, 9)).scene));
  const auto b =
      problemFromConfig(YAML::Load("{scenario: paper, number: 3, seed: 4}"), "run.yaml", ".", 9);
  EXPECT_EQ(describe(*b.scene), describe(*generateScenario(paperScenario(3, 4)).scene));
  const auto c = problemFromConfig(
      YAML::Load("{scenario: obstructed_pick_place, obstructions: 2, cardinal_posts: true}"),
      "run.yaml", ".", 9);
  EXPECT_EQ(c.scene->bodyNames(BodyKind::Movable).size(), 3u);
  EXPECT_EQ(c.scene->bodyNames(BodyKind::Fixed).size(), 4u);
}

TEST(ProblemFromConfig, AListOfNumbersIsAMixTheSeedPicksFrom) {
  // Scenario 2 has two obstructions, 4 has posts: each seed's scene is one of the two, the
  // same for the same seed, and both occur.
  std::set<int> seen;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const std::string scene = describe(
        *problemFromConfig(YAML::Load("{scenario: paper, number: [2, 4]}"), "run.yaml", ".", seed)
             .scene);
    int matched = 0;
    for (int n : {2, 4}) {
      if (scene == describe(*generateScenario(paperScenario(n, seed)).scene)) matched = n;
    }
    ASSERT_NE(matched, 0) << "seed " << seed;
    seen.insert(matched);
  }
  EXPECT_EQ(seen, (std::set<int>{2, 4}));
  EXPECT_NE(problemError("{scenario: paper, number: []}").find("number: the list"),
            std::string::npos);
  EXPECT_NE(problemError("{scenario: paper, number: [1, 7]}").find("number: every scenario"),
            std::string::npos);
}

// `layout: reach`: the arm's reach comes from the model (pr2_lite has the PR2's arm: 0.1 +
// 0.4 + 0.321 m of links and a tool frame 0.18 m past the wrist), the table is centred on
// the target can, so the obstruction ring reaches round it on the table, and arms that do
// not reach the grasp height (or no robot at all) are refused at the key.
TEST(ProblemFromConfig, TheReachLayoutPutsTheCanWhereTheArmsReachAndTheTableRoundIt) {
  const auto robot = RobotModel::load(test::pr2LiteUrdf());
  const GeneratorRobot pr2{robot, findArms(*robot)};
  const RobotState state = startState(robot, robotStart(pr2));
  std::vector<ArmReach> reaches;
  for (const ArmInfo& arm : pr2.arms) reaches.push_back(armReach(state, arm));
  ASSERT_EQ(reaches.size(), 2u);
  EXPECT_NEAR(reaches[0].length, 1.001, 0.002);
  const double ahead = reachAhead(reaches, 0.925, 0.88);  // the generator's 88%
  ASSERT_GT(ahead, 0.5);
  EXPECT_LT(ahead, 0.88);  // not beyond 88% of the arm from the shoulder

  bool behind = false;  // an obstruction between the robot and the can, as the paper's ring has
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const auto problem = problemFromConfig(
        YAML::Load("{scenario: paper, number: 2, layout: reach}"), "run.yaml", ".", seed, pr2);
    const Scene& scene = *problem.scene;
    const Eigen::Vector2d can = xy(scene.body("can1").pose);
    EXPECT_NEAR(can.x(), ahead, 0.031);
    EXPECT_NEAR(xy(scene.body("table").pose).x(), ahead, 1e-9);
    for (const auto& name : scene.bodyNames(BodyKind::Movable)) {
      if (name == "can1") continue;
      const Eigen::Vector2d p = xy(scene.body(name).pose);
      EXPECT_LE((p - can).norm(), 0.25 + 1e-9) << name;
      behind = behind || p.x() < can.x() - 0.1;
    }
  }
  EXPECT_TRUE(behind);
  // The fixed layout is unchanged by the reach: it ignores it.
  EXPECT_EQ(describe(*problemFromConfig(YAML::Load("{scenario: paper, number: 2}"), "run.yaml", ".",
                                        3, pr2)
                          .scene),
            describe(*generateScenario(paperScenario(2, 3)).scene));
  // An arm too short for the grasp height reaches nowhere ahead; the generator says so at
  // `layout`, as it does without a robot model.
  EXPECT_EQ(reachAhead({ArmReach{Eigen::Vector3d(0, 0, 2.0), 0.5}}, 0.925, 0.88), 0.0);
  const std::string no_robot = problemError("{scenario: paper, number: 1, layout: reach}");
  EXPECT_NE(no_robot.find("problem.layout"), std::string::npos) << no_robot;
  EXPECT_NE(no_robot.find("needs the run's robot model"), std::string::npos) << no_robot;
  EXPECT_NE(problemError("{scenario: paper, number: 1, layout: round}").find("unknown layout"),
            std::string::npos);
}

TEST(ProblemFromConfig, IsStrict) {
  const std::string unknown = problemError("{scenario: paper, number: 1, colour: red}");
  EXPECT_NE(unknown.find("colour"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("run.yaml"), std::string::npos) << unknown;

  const std::string number = problemError("{scenario: paper, number: 6}");
  EXPECT_NE(number.find("number"), std::string::npos) << number;
  const std::string obstructions =
      problemError("{scenario: obstructed_pick_place, obstructions: 4}");
  EXPECT_NE(obstructions.find("obstructions"), std::string::npos) << obstructions;
  const std::string turn =
      problemError("{scenario: obstructed_pick_place, cardinal_posts: true, post_turn: 60}");
  EXPECT_NE(turn.find("problem.post_turn: must be 0 to 45 degrees"), std::string::npos) << turn;
  EXPECT_NE(
      problemError("{scenario: obstructed_pick_place, post_offset: -0.1}").find("post_offset"),
      std::string::npos);
  const std::string kind = problemError("{scenario: kitchen}");
  EXPECT_NE(kind.find("kitchen"), std::string::npos) << kind;
  EXPECT_NE(problemError("{number: 2}"), "");  // neither a scenario nor a scene
  // A key of the other form is unknown too.
  const std::string mixed = problemError("{scenario: paper, number: 1, object: can1}");
  EXPECT_NE(mixed.find("object"), std::string::npos) << mixed;
}

TEST(ProblemFromConfig, SceneFilesAreCheckedToo) {
  const std::string scenes = (test::sourceDir() / "examples/scenes").string();
  auto load = [&](const std::string& yaml) {
    return problemFromConfig(YAML::Load(yaml), "run.yaml", scenes, 1);
  };
  const auto problem = load("{scene: blocked_can.yaml, object: can1, region: target}");
  EXPECT_EQ(problem.goal.front().object, "can1");
  EXPECT_EQ(problem.stash_regions, std::vector<std::string>{"stash1"});
  auto message = [&](const std::string& yaml) { return test::configErrorOf([&] { load(yaml); }); };
  const std::string unknown = message("{scene: blocked_can.yaml, colour: red}");
  EXPECT_NE(unknown.find("colour"), std::string::npos) << unknown;
  const std::string fixed = message("{scene: blocked_can.yaml, object: post_left}");
  EXPECT_NE(fixed.find("post_left"), std::string::npos) << fixed;
  const std::string region = message("{scene: blocked_can.yaml, region: kitchen}");
  EXPECT_NE(region.find("kitchen"), std::string::npos) << region;
  const std::string stash = message("{scene: blocked_can.yaml, stash_regions: [target]}");
  EXPECT_NE(stash.find("stash_regions"), std::string::npos) << stash;
  EXPECT_NE(message("{obstructions: 2}").find("exactly one of 'scenario'"), std::string::npos);
  EXPECT_NE(message("{scenario: paper, scene: b.yaml}").find("exactly one of"), std::string::npos);
  const std::string flag = message("{scene: blocked_can.yaml, base_motion: true}");
  EXPECT_NE(flag.find("base_motion: is no longer set by hand"), std::string::npos) << flag;
  const std::string missing = message("{scene: no_such_scene.yaml}");
  EXPECT_NE(missing.find("problem.scene: file not found"), std::string::npos) << missing;
}

TEST(ProblemFromConfig, AGoalIsAListOfPlacements) {
  const std::string scenes = (test::sourceDir() / "examples/scenes").string();
  auto load = [&](const std::string& yaml) {
    return problemFromConfig(YAML::Load(yaml), "run.yaml", scenes, 1);
  };
  const auto problem = load(
      "{scene: set_table.yaml, goal: [{object: cup, region: cup_mat}, "
      "{object: jar, region: jar_mat}]}");
  ASSERT_EQ(problem.goal.size(), 2u);
  EXPECT_EQ(problem.goal[1].object, "jar");
  EXPECT_EQ(problem.goal[1].region, "jar_mat");
  // The regions no goal names are where obstructions may go.
  EXPECT_EQ(problem.stash_regions, std::vector<std::string>{"bowl_mat"});
  EXPECT_EQ(pddl::toPddl(pickPlacePddlProblem(problem, {}).goal),
            "(and (at cup cup_mat) (at jar jar_mat))");
  auto message = [&](const std::string& yaml) { return test::configErrorOf([&] { load(yaml); }); };
  const std::string twice = message(
      "{scene: set_table.yaml, goal: [{object: cup, region: cup_mat}, {object: cup, region: "
      "jar_mat}]}");
  EXPECT_NE(twice.find("problem.goal[1]"), std::string::npos) << twice;
  EXPECT_NE(twice.find("placed twice"), std::string::npos) << twice;
  const std::string both = message("{scene: set_table.yaml, goal: [], object: cup}");
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
  const std::string unknown =
      message("{scene: set_table.yaml, goal: [{object: cup, region: cup_mat, colour: 1}]}");
  EXPECT_NE(unknown.find("colour"), std::string::npos) << unknown;
}

}  // namespace
}  // namespace refinery
