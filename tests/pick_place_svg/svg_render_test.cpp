// renderRunSvg: the picture parses as XML, draws every body and region under its name,
// puts world points where the orientation says (x up, y left), and draws a tool-frame
// path per arm trajectory of a solved run (none for an unsolved one).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "manipulation/manipulation_domain.h"
#include "pictures/picture_hints.h"
#include "pictures/svg_render.h"
#include "refinery/error.h"
#include "refinery/pddl/problem_builder.h"
#include "refinery/pipeline.h"
#include "refinery/plan_steps.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"
#include "svg_xml.h"
#include "test_support.h"

namespace refinery::app {
namespace {

using test::byTagAndClass;
using test::number;

constexpr double kTolerance = 0.011;  // the picture's numbers have two decimals

std::shared_ptr<const RobotModel> pr2Lite() {
  RobotLoadOptions options;
  options.load_meshes = false;
  return RobotModel::load(test::sourceDir() / "examples/models/pr2_lite/pr2_lite.urdf", options);
}

ManipulationProblem testProblem() {
  SceneBuilder b;
  Pose floor = Pose::Identity();
  floor.translation() = Eigen::Vector3d(1.0, 0.0, 0.0);
  b.addTable("table", TableSpec{}, floor);
  const Shape can = Shape::cylinder(0.05, 0.25);
  b.addMovable("can1", can, b.poseOn("table", can, 1.0, 0.0));
  b.addMovable("can2", can, b.poseOn("table", can, 1.0, 0.3));
  b.addMovable("can3", can, b.poseOn("table", can, 1.2, 0.0));
  const Shape box = Shape::box(0.1, 0.06, 0.2);
  b.addMovable("box1", box, b.poseOn("table", box, 0.9, -0.3, 0.5));
  const Shape post = Shape::cylinder(0.02, 0.4);
  b.addFixed("post1", post, b.poseOn("table", post, 1.25, 0.4));
  b.addRegionOn("target", "table", 1.1, -0.4, Eigen::Vector2d(0.15, 0.15));
  b.addRegionOn("stash1", "table", 0.8, 0.5, Eigen::Vector2d(0.12, 0.12));
  ManipulationProblem problem;
  problem.scene = b.build();
  problem.stash_regions = {"stash1"};
  return problem;
}

PlanParameter parameter(const std::string& name, const std::string& type, const std::string& target,
                        const Eigen::Vector3d& frame, const Eigen::VectorXd& value,
                        bool assigned = true) {
  PlanParameter p;
  p.name = name;
  p.type = type;
  p.role = type.rfind("grasp", 0) == 0 ? "grasp" : type.rfind("putdown", 0) == 0 ? "place" : "base";
  p.target = target;
  p.frame = Pose::Identity();
  p.frame.translation() = frame;
  p.assigned = assigned;
  p.value.values = value;
  return p;
}

struct Fixture {
  ManipulationProblem problem = testProblem();
  std::shared_ptr<const RobotModel> robot = pr2Lite();
  std::vector<ArmInfo> arms = findArms(*robot);
};

/// What the pick-place domain would have the picture highlight.
SvgRenderOptions svgOptionsFor(const ManipulationProblem& problem) {
  return app::svgOptionsFor(app::pictureHintsOf(pickPlacePddlProblem(problem, {}), *problem.scene));
}

/// An unsolved run: the scene, the robot at the origin, three sampled values and one
/// that was never assigned.
RunOutcome unsolvedRun(const Fixture& f) {
  RunOutcome out;
  out.solved = false;
  out.status = RunStatus::RefinementFailed;
  out.message = "replans used up";
  out.scene = f.problem.scene;
  out.initial_state = std::make_unique<GeometricState>(initialState(f.problem, f.robot));
  out.final_refinement.mp_calls = 7;
  out.all_refinements.mp_calls = 19;
  const double z = f.problem.scene->body("can1").pose.translation().z();
  out.parameters.push_back(parameter("gp_can1_left", "grasp_pose_left", "can1",
                                     Eigen::Vector3d(1.0, 0.0, z),
                                     Eigen::Vector3d(-0.1, 0.02, 0.03)));
  out.parameters.push_back(parameter("pd_target_left", "putdown_pose_left", "target",
                                     Eigen::Vector3d(1.1, -0.4, z),
                                     Eigen::Vector3d(-0.08, 0.0, 0.05)));
  PlanParameter start = parameter("bp_start", "base_pose", "start", Eigen::Vector3d::Zero(),
                                  Eigen::Vector3d(0.0, 0.0, 0.0));
  start.fixed = true;
  out.parameters.push_back(start);
  out.parameters.push_back(parameter("gp_can2_left", "grasp_pose_left", "can2",
                                     Eigen::Vector3d(1.0, 0.3, z), Eigen::Vector3d::Zero(),
                                     /*assigned=*/false));
  return out;
}

Trajectory armTrajectory(const GeometricState& start, const std::string& group,
                         const std::string& phase, int steps, double step) {
  Trajectory t;
  t.action = "(grasp left can1 gp_can1_left bp_start)";
  t.phase = phase;
  t.group = group;
  t.start = std::make_shared<const GeometricState>(start);
  const JointGroup& g = start.robot.model().group(group);
  Eigen::VectorXd q = start.robot.groupPositions(g);
  for (int i = 0; i < steps; ++i) {
    t.waypoints.push_back(q);
    q[0] += step;  // the shoulder pans: the tool frame sweeps across the table
    q[1] += 0.5 * step;
  }
  return t;
}

/// A solved run: two arm trajectories, a base motion, can1 put on the target region.
RunOutcome solvedRun(const Fixture& f) {
  RunOutcome out = unsolvedRun(f);
  out.solved = true;
  out.status = RunStatus::Solved;
  out.message.clear();
  const GeometricState& initial = *out.initial_state;
  out.trajectories.push_back(armTrajectory(initial, "left_arm", "transit", 4, 0.2));
  out.trajectories.push_back(armTrajectory(initial, "right_arm", "approach", 3, -0.1));
  Trajectory base;
  base.action = "(move-base bp_start bp_can1)";
  base.phase = "base";
  base.group = "base";
  base.start = std::make_shared<const GeometricState>(initial);
  base.waypoints = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-0.1, 0.05, 0.05),
                    Eigen::Vector3d(-0.2, 0.1, 0.1)};
  out.trajectories.push_back(base);
  out.final_state = std::make_unique<GeometricState>(initial);
  out.final_state->robot.setGroupPositions(f.robot->group("base"), base.waypoints.back());
  Pose placed = f.problem.scene->body("can1").pose;
  placed.translation().head<2>() = Eigen::Vector2d(1.1, -0.4);
  out.final_state->scene.setPose("can1", placed);
  return out;
}

struct Parsed {
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLElement* root = nullptr;
  double scale = 0.0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  explicit Parsed(const std::string& svg) {
    EXPECT_EQ(doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
    root = doc.RootElement();
    EXPECT_NE(root, nullptr);
    if (root == nullptr) return;
    EXPECT_STREQ(root->Name(), "svg");
    scale = number(root, "data-scale");
    origin = Eigen::Vector2d(number(root, "data-origin-x"), number(root, "data-origin-y"));
  }
  /// The `<g data-name=NAME>` of class `cls`.
  const tinyxml2::XMLElement* group(const std::string& cls, const std::string& name) const {
    for (const auto* g : byTagAndClass(root, "g", cls)) {
      if (g->Attribute("data-name", name.c_str()) != nullptr) return g;
    }
    return nullptr;
  }
  std::set<std::string> names(const std::string& cls) const {
    std::set<std::string> out;
    for (const auto* g : byTagAndClass(root, "g", cls)) out.insert(g->Attribute("data-name"));
    return out;
  }
};

TEST(RunSvg, TheHintsAreReadOffTheProblemsGoal) {
  // No domain says what to highlight: the goal's bodies and regions, and the regions the
  // problem offers but no goal names (spare), spelled as the scene spells them.
  const auto scene = Scene::load(test::sourceDir() / "examples/scenes/set_table.yaml");
  pddl::ProblemBuilder problem("p", "d", "test");
  problem.objects({"cup", "bowl", "jar"}, "obj").objects({"cup_mat", "bowl_mat"}, "location");
  problem.goal("at", {"CUP", "cup_mat"}).goal("near", {"cup", "jar"});
  const app::PictureHints hints = app::pictureHintsOf(problem.problem(), *scene);
  EXPECT_EQ(hints.goal_objects, (std::vector<std::string>{"cup", "jar"}));
  EXPECT_EQ(hints.goal_regions, std::vector<std::string>{"cup_mat"});
  EXPECT_EQ(hints.spare_regions, std::vector<std::string>{"bowl_mat"});  // jar_mat: not offered
}

TEST(RunSvg, ParsesAndDrawsEveryBodyAndRegionWithItsName) {
  Fixture f;
  const std::string svg = renderRunSvg(unsolvedRun(f), *f.robot, f.arms, svgOptionsFor(f.problem));
  Parsed p(svg);
  ASSERT_NE(p.root, nullptr);
  std::set<std::string> bodies;
  for (const auto& b : f.problem.scene->bodies()) bodies.insert(b.name);
  EXPECT_EQ(p.names("body"), bodies);
  EXPECT_EQ(p.names("region"), (std::set<std::string>{"target", "stash1"}));
  for (const auto& name : bodies) {
    const auto* g = p.group("body", name);
    ASSERT_NE(g, nullptr) << name;
    EXPECT_NE(test::textOf(g).find(name), std::string::npos) << name << " is not labelled";
    EXPECT_NE(g->FirstChildElement(), nullptr);
  }
  for (const char* name : {"target", "stash1"}) {
    EXPECT_NE(test::textOf(p.group("region", name)).find(name), std::string::npos) << name;
  }
  // The roles: can1 is the target, the other movables obstructions, the post fixed; the
  // goal region in full colour (red by default), the stash region lighter.
  EXPECT_TRUE(test::hasClass(*p.group("body", "can1"), "target"));
  EXPECT_TRUE(test::hasClass(*p.group("body", "can2"), "obstruction"));
  EXPECT_TRUE(test::hasClass(*p.group("body", "post1"), "fixed"));
  EXPECT_TRUE(test::hasClass(*p.group("body", "table"), "table"));
  const auto* goal = p.group("region", "target")->FirstChildElement("polygon");
  ASSERT_NE(goal, nullptr);
  EXPECT_STREQ(goal->Attribute("fill"), "#ff0000");
  EXPECT_DOUBLE_EQ(number(goal, "fill-opacity"), 1.0);
  EXPECT_TRUE(test::hasClass(*p.group("region", "stash1"), "stash"));
  EXPECT_LT(number(p.group("region", "stash1")->FirstChildElement("polygon"), "fill-opacity"), 0.5);
}

TEST(RunSvg, WorldPointsLandWhereTheOrientationSays) {
  Fixture f;
  const SvgRenderOptions options = svgOptionsFor(f.problem);
  Parsed p(renderRunSvg(unsolvedRun(f), *f.robot, f.arms, options));
  ASSERT_NE(p.root, nullptr);
  // The scene is small: drawn at the requested scale.
  EXPECT_DOUBLE_EQ(p.scale, options.pixels_per_metre);
  auto circle = [&](const std::string& name) {
    const auto* c = p.group("body", name)->FirstChildElement("circle");
    EXPECT_NE(c, nullptr) << name;
    return c;
  };
  const auto* can1 = circle("can1");  // world (1.0, 0.0)
  const auto* can2 = circle("can2");  // world (1.0, 0.3): 0.3 m to the left
  const auto* can3 = circle("can3");  // world (1.2, 0.0): 0.2 m up
  EXPECT_NEAR(number(can1, "cx"), p.origin.x() - p.scale * 0.0, kTolerance);
  EXPECT_NEAR(number(can1, "cy"), p.origin.y() - p.scale * 1.0, kTolerance);
  EXPECT_NEAR(number(can1, "r"), 0.05 * p.scale, kTolerance);
  EXPECT_NEAR(number(can2, "cx") - number(can1, "cx"), -0.3 * 400.0, kTolerance);
  EXPECT_NEAR(number(can2, "cy"), number(can1, "cy"), kTolerance);
  EXPECT_NEAR(number(can3, "cy") - number(can1, "cy"), -0.2 * 400.0, kTolerance);
  EXPECT_NEAR(number(can3, "cx"), number(can1, "cx"), kTolerance);
  // Everything lies inside the picture.
  const double width = number(p.root, "width");
  const double height = number(p.root, "height");
  for (const auto* c : {can1, can2, can3}) {
    EXPECT_GT(number(c, "cx"), 0.0);
    EXPECT_LT(number(c, "cx"), width);
    EXPECT_GT(number(c, "cy"), 0.0);
    EXPECT_LT(number(c, "cy"), height);
  }
  // The box (yawed 0.5 rad) is a quadrilateral centred on (0.9, -0.3).
  const auto* box = p.group("body", "box1")->FirstChildElement("polygon");
  ASSERT_NE(box, nullptr);
  const auto corners = test::pathPoints(box->Attribute("points"));
  ASSERT_EQ(corners.size(), 4u);
  double sx = 0.0, sy = 0.0;
  for (const auto& [x, y] : corners) {
    sx += x / 4.0;
    sy += y / 4.0;
  }
  EXPECT_NEAR(sx, p.origin.x() + 0.3 * 400.0, kTolerance);
  EXPECT_NEAR(sy, p.origin.y() - 0.9 * 400.0, kTolerance);
  // The scale bar is as long as it says.
  const auto bars = byTagAndClass(p.root, "g", "scale-bar");
  ASSERT_EQ(bars.size(), 1u);
  const auto* line = bars[0]->FirstChildElement("line");
  ASSERT_NE(line, nullptr);
  EXPECT_NEAR(number(line, "x2") - number(line, "x1"), number(bars[0], "data-length-m") * 400.0,
              kTolerance);
}

TEST(RunSvg, LargeScenesShrinkToTheMaximumSize) {
  Fixture f;
  SvgRenderOptions options = svgOptionsFor(f.problem);
  options.max_drawing_px = 300.0;
  Parsed p(renderRunSvg(unsolvedRun(f), *f.robot, f.arms, options));
  ASSERT_NE(p.root, nullptr);
  EXPECT_LT(p.scale, options.pixels_per_metre);
  const auto* can1 = p.group("body", "can1")->FirstChildElement("circle");
  const auto* can2 = p.group("body", "can2")->FirstChildElement("circle");
  EXPECT_NEAR(number(can2, "cx") - number(can1, "cx"), -0.3 * p.scale, kTolerance);
}

TEST(RunSvg, UnsolvedRunShowsTheLastValuesAndNoPaths) {
  Fixture f;
  Parsed p(renderRunSvg(unsolvedRun(f), *f.robot, f.arms, svgOptionsFor(f.problem)));
  ASSERT_NE(p.root, nullptr);
  EXPECT_TRUE(byTagAndClass(p.root, "path", "ee-path").empty());
  EXPECT_TRUE(byTagAndClass(p.root, "g", "final-object").empty());
  // The assigned values, not the unassigned one, nor the fixed start (the robot's
  // footprint shows it).
  EXPECT_EQ(p.names("parameter"), (std::set<std::string>{"gp_can1_left", "pd_target_left"}));
  // The grasp value sits at the object's centre + its xy: world (0.9, 0.02).
  const auto* grasp = p.group("parameter", "gp_can1_left")->FirstChildElement("circle");
  ASSERT_NE(grasp, nullptr);
  EXPECT_NEAR(number(grasp, "cx"), p.origin.x() - p.scale * 0.02, kTolerance);
  EXPECT_NEAR(number(grasp, "cy"), p.origin.y() - p.scale * 0.9, kTolerance);
  // The robot is drawn where it starts, and only there.
  EXPECT_EQ(byTagAndClass(p.root, "g", "start").size(), 1u);
  EXPECT_TRUE(byTagAndClass(p.root, "g", "end").empty());
  // The title says what happened, the message follows.
  const std::string text = test::textOf(p.root);
  EXPECT_NE(text.find("refinement_failed"), std::string::npos);
  EXPECT_NE(text.find("7 MP calls (19 over all plans)"), std::string::npos);
  EXPECT_NE(text.find("replans used up"), std::string::npos);
}

TEST(RunSvg, SolvedRunDrawsAToolFramePathPerArmTrajectory) {
  Fixture f;
  const RunOutcome run = solvedRun(f);
  Parsed p(renderRunSvg(run, *f.robot, f.arms, svgOptionsFor(f.problem)));
  ASSERT_NE(p.root, nullptr);
  const auto paths = byTagAndClass(p.root, "path", "ee-path");
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_STREQ(paths[0]->Attribute("data-phase"), "transit");
  EXPECT_STREQ(paths[1]->Attribute("data-phase"), "approach");
  EXPECT_STREQ(paths[0]->Attribute("data-arm"), "left");
  EXPECT_STREQ(paths[1]->Attribute("data-arm"), "right");
  EXPECT_STRNE(paths[0]->Attribute("stroke"), paths[1]->Attribute("stroke"));
  // Each point is the tool frame's forward kinematics at a waypoint.
  for (std::size_t k = 0; k < 2; ++k) {
    const Trajectory& t = run.trajectories[k];
    const auto points = test::pathPoints(paths[k]->Attribute("d"));
    ASSERT_EQ(points.size(), t.waypoints.size());
    const ArmInfo& arm = k == 0 ? f.arms[0].group == "left_arm" ? f.arms[0] : f.arms[1]
                         : f.arms[0].group == "right_arm" ? f.arms[0]
                                                          : f.arms[1];
    for (std::size_t i = 0; i < points.size(); ++i) {
      RobotState s = t.start->robot;
      s.setGroupPositions(f.robot->group(t.group), t.waypoints[i]);
      const Eigen::Vector3d tool = s.linkPose(f.robot->linkIndex(arm.tip_link)).translation();
      EXPECT_NEAR(points[i].first, p.origin.x() - p.scale * tool.y(), kTolerance);
      EXPECT_NEAR(points[i].second, p.origin.y() - p.scale * tool.x(), kTolerance);
    }
    // The points differ: the path really follows the waypoints.
    EXPECT_GT(std::abs(points.front().first - points.back().first) +
                  std::abs(points.front().second - points.back().second),
              5.0);
  }
  // One numbered badge per plan step that moved something (the grasp and the base motion).
  std::set<std::string> steps;
  for (const auto* g : byTagAndClass(p.root, "g", "step")) steps.insert(g->Attribute("data-step"));
  EXPECT_EQ(steps, (std::set<std::string>{"1", "2"}));
  // The base moved: its path, and the robot at the end.
  EXPECT_EQ(byTagAndClass(p.root, "path", "base-path").size(), 1u);
  EXPECT_EQ(byTagAndClass(p.root, "g", "end").size(), 1u);
  // can1 ends on the target region; the others stay where they were.
  EXPECT_EQ(p.names("final-object"), (std::set<std::string>{"can1"}));
  const auto* moved = p.group("final-object", "can1")->FirstChildElement("circle");
  ASSERT_NE(moved, nullptr);
  EXPECT_NEAR(number(moved, "cx"), p.origin.x() + p.scale * 0.4, kTolerance);
  EXPECT_NEAR(number(moved, "cy"), p.origin.y() - p.scale * 1.1, kTolerance);
}

TEST(RunSvg, TextIsEscaped) {
  Fixture f;
  SvgRenderOptions options = svgOptionsFor(f.problem);
  options.subtitle = "a < b & \"c\" > 'd'";
  Parsed p(renderRunSvg(unsolvedRun(f), *f.robot, f.arms, options));
  ASSERT_NE(p.root, nullptr);
  EXPECT_NE(test::textOf(p.root).find(options.subtitle), std::string::npos);
}

TEST(RunSvg, ARunWithoutASceneIsAnError) {
  Fixture f;
  RunOutcome nothing;
  nothing.status = RunStatus::TaskPlanningFailed;
  EXPECT_THROW(renderRunSvg(nothing, *f.robot, f.arms), Error);
}

}  // namespace
}  // namespace refinery::app
