// The learned sampler's features on the paper's table (examples/scenes/paper_table.yaml:
// can1 at (1.05, 0) with two obstructions on the robot's side, at x = 0.9), on hand-made
// plans, and without a scene.
#include <gtest/gtest.h>

#include <map>

#include "feature_set.h"
#include "learning_support.h"
#include "refinery/plan_steps.h"
#include "refinery/refinement/refinement_problem.h"
#include "refinery/scene.h"
#include "test_support.h"

namespace refinery::learned {
namespace {

using testing::cubeContext;
using testing::vec;

class LearnedFeatures : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = Scene::load(test::sourceDir() / "examples/scenes/paper_table.yaml");
    state_ = std::make_unique<SceneState>(scene_);
  }

  /// A grasp of can1 with the left arm, the bounds' frame at the can.
  SampleContext graspContext() const {
    SampleContext context = cubeContext("grasp_pose_left");
    context.frame = Pose::Identity();
    context.frame.translation() = state_->pose("can1").translation();
    context.scene = scene_.get();
    context.state = state_.get();
    return context;
  }

  double feature(const std::string& name, const SampleContext& context,
                 const Eigen::VectorXd& x) const {
    const FeatureSet set = FeatureSet::named({name});
    return set.evaluate(makeFeatureContext(context), x)[0];
  }

  std::shared_ptr<const Scene> scene_;
  std::unique_ptr<SceneState> state_;
};

/// The typed steps the pick-place domain gives for (grasp ARM OBJ GP BASE), (putdown ARM OBJ
/// PD REGION BASE) and (move-base FROM TO): each argument's role, and the index of the plan
/// parameter it is (`index`: symbol -> index; -1 for symbols not in it).
std::vector<PlanStepInfo> typedSteps(const std::vector<std::vector<std::string>>& steps,
                                     const std::map<std::string, int>& index = {}) {
  const std::map<std::string, std::vector<const char*>> roles{
      {"grasp", {"arm", "object", "grasp", "base"}},
      {"putdown", {"arm", "object", "place", "support", "base"}},
      {"move-base", {"", "base"}}};
  std::vector<PlanStepInfo> out;
  for (const auto& words : steps) {
    PlanStepInfo step;
    step.action = words[0];
    for (std::size_t i = 1; i < words.size(); ++i) {
      const auto it = index.find(words[i]);
      step.arguments.push_back(
          {words[i], "", roles.at(step.action)[i - 1], it == index.end() ? -1 : it->second});
    }
    out.push_back(step);
  }
  return out;
}

/// Points on a horizontal ring of radius r around the target, angle 0 = +x.
Eigen::VectorXd ring(double angle, double r = 0.12) {
  return Eigen::Vector3d(r * std::cos(angle), r * std::sin(angle), 0.0);
}

TEST_F(LearnedFeatures, ObstructionApproachIsLowestFromTheSideOppositeTheObstructions) {
  const SampleContext context = graspContext();
  const double opposite = feature("obstruction_approach", context, ring(0.0));
  const double between = feature("obstruction_approach", context, ring(M_PI));
  EXPECT_GT(between, 0.5);    // between the can and the obstructions (the robot's side)
  EXPECT_LT(opposite, -0.5);  // behind the can, away from them
  for (int k = 1; k < 16; ++k) {
    const double value = feature("obstruction_approach", context, ring(2 * M_PI * k / 16));
    EXPECT_GT(value, opposite) << "direction " << k;
    EXPECT_LE(value, 1.0);
    EXPECT_GE(value, -1.0);
  }
}

TEST_F(LearnedFeatures, ObstructionDistanceIsHighNearObstructionsAndIgnoresTheTarget) {
  const SampleContext context = graspContext();
  const double near = feature("obstruction_distance", context, ring(M_PI));
  const double far = feature("obstruction_distance", context, ring(0.0));
  EXPECT_GT(near, 0.5);
  EXPECT_LT(far, 0.2);
  EXPECT_GT(far, 0.0);
  // Without the obstructions (only can1, the target, would be left) it is 0.
  const FeatureContext fc = makeFeatureContext(context);
  ASSERT_EQ(fc.obstructions.size(), 2u);
  EXPECT_EQ(fc.obstructions[0].name, "obstruction1");
  EXPECT_NEAR(fc.obstructions[0].radius, 0.05, 1e-12);
}

// A fixed post next to the target counts as an obstruction (scenario 4's posts), unless the
// feature is told `fixed: false`; the table the objects stand on never does.
TEST_F(LearnedFeatures, FixedBodiesAreObstructionsUnlessTheFeatureExcludesThem) {
  SceneBuilder builder;
  builder.addTable("table", TableSpec{}, Pose::Identity());
  const Shape can = Shape::cylinder(0.03, 0.12);
  builder.addMovable("can1", can, builder.poseOn("table", can, 0.0, 0.0));
  const Shape post = Shape::cylinder(0.012, 0.3);
  builder.addFixed("post", post, builder.poseOn("table", post, -0.12, 0.0));
  const auto scene = builder.build();
  SampleContext context = cubeContext("grasp_pose_left");
  context.target = "can1";
  context.frame = Pose::Identity();
  context.frame.translation() = scene->body("can1").pose.translation();
  context.scene = scene.get();
  const FeatureContext fc = makeFeatureContext(context);
  ASSERT_EQ(fc.obstructions.size(), 1u);
  EXPECT_EQ(fc.obstructions[0].name, "post");
  EXPECT_TRUE(fc.obstructions[0].fixed);

  const auto evaluate = [&](const char* yaml, const Eigen::VectorXd& x) {
    const FeatureSet set = FeatureSet::fromYaml(YAML::Load(yaml), "run.yaml", "features");
    return set.evaluate(fc, x)[0];
  };
  const Eigen::VectorXd by_the_post = ring(M_PI, 0.1);
  const Eigen::VectorXd away = ring(0.0, 0.1);
  // 3-D distance to the post's frame, half way up it: 2 cm out and 9 cm down from there.
  EXPECT_NEAR(evaluate("[obstruction_distance]", by_the_post),
              std::exp(-(std::hypot(0.02, 0.09) - 0.012) / 0.1), 1e-9);
  EXPECT_LT(evaluate("[obstruction_distance]", away), 0.2);
  EXPECT_EQ(evaluate("[{obstruction_distance: {fixed: false}}]", by_the_post), 0.0);
  EXPECT_GT(evaluate("[obstruction_approach]", by_the_post), 0.5);
  EXPECT_LT(evaluate("[obstruction_approach]", away), -0.5);
  EXPECT_EQ(evaluate("[{obstruction_approach: {fixed: false}}]", by_the_post), 0.0);
}

TEST_F(LearnedFeatures, HeldObjectsAndTheObjectPutDownAreNotObstructions) {
  // A putdown's target is the region; the operator names the object, which is no obstruction
  // to its own putdown. A held object is not in the way either.
  SampleContext context = graspContext();
  context.parameter = "pd_putdown_left";
  context.type = "putdown_pose_left";
  context.target = "putdown";
  context.role = "place";
  context.index = 1;
  const std::vector<PlanStepInfo> ops =
      typedSteps({{"grasp", "left", "can1", "gp_can1_left", "bp_start"},
                  {"putdown", "left", "can1", "pd_putdown_left", "putdown", "bp_start"}},
                 {{"gp_can1_left", 0}, {"pd_putdown_left", 1}});
  context.steps = &ops;
  state_->attach("obstruction2", "l_gripper_tool_frame", Pose::Identity());
  const FeatureContext fc = makeFeatureContext(context);
  EXPECT_EQ(fc.subject, "can1");
  ASSERT_EQ(fc.obstructions.size(), 1u);
  EXPECT_EQ(fc.obstructions[0].name, "obstruction1");
}

TEST_F(LearnedFeatures, ABasePoseByARegionIsAboutTheObjectPutThere) {
  SampleContext context;
  context.parameter = "bp_putdown";
  context.type = "base_pose";
  context.target = "putdown";
  context.bounds.lower = Eigen::Vector2d(-0.5, -0.5);
  context.bounds.upper = Eigen::Vector2d(0.5, 0.5);
  context.scene = scene_.get();  // no state: the scene's initial poses
  context.role = "base";
  context.index = 2;
  const std::vector<PlanStepInfo> ops =
      typedSteps({{"grasp", "left", "can1", "gp_can1_left", "bp_start"},
                  {"move-base", "bp_start", "bp_putdown"},
                  {"putdown", "left", "can1", "pd_putdown_left", "putdown", "bp_putdown"}},
                 {{"bp_start", 0}, {"gp_can1_left", 1}, {"bp_putdown", 2}, {"pd_putdown_left", 3}});
  context.steps = &ops;
  const FeatureContext fc = makeFeatureContext(context);
  EXPECT_EQ(fc.subject, "can1");
  EXPECT_EQ(fc.obstructions.size(), 2u);
  EXPECT_FALSE(fc.base_position.has_value());
}

TEST_F(LearnedFeatures, TargetDistanceAndHeightAreNormalisedByTheBounds) {
  const SampleContext context = graspContext();
  EXPECT_EQ(feature("target_distance", context, vec({0, 0, 0})), 0.0);
  EXPECT_NEAR(feature("target_distance", context, vec({0.15, -0.15, 0.15})), 1.0, 1e-12);
  EXPECT_NEAR(feature("target_distance", context, vec({0.075, 0.075, -0.075})), 0.5, 1e-12);
  EXPECT_NEAR(feature("height", context, vec({0.1, 0, 0.15})), 1.0, 1e-12);
  EXPECT_NEAR(feature("height", context, vec({0, 0, -0.075})), -0.5, 1e-12);
  SampleContext base;
  base.type = "base_pose";
  base.bounds.lower = Eigen::Vector2d(-0.5, -0.5);
  base.bounds.upper = Eigen::Vector2d(0.5, 0.5);
  EXPECT_EQ(feature("height", base, vec({0.3, 0.2})), 0.0);
  EXPECT_NEAR(feature("target_distance", base, vec({0.3, 0.4})), 0.5 / std::sqrt(0.5), 1e-12);
}

TEST_F(LearnedFeatures, RbfHasOneBumpPerGridCellPeakingAtItsCentre) {
  SampleContext context;
  context.bounds.lower = Eigen::Vector2d(0.0, 0.0);
  context.bounds.upper = Eigen::Vector2d(3.0, 6.0);
  YAML::Node list = YAML::Load("[{rbf: {k: 3}}]");
  const FeatureSet set = FeatureSet::fromYaml(list, "t.yaml", "features");
  ASSERT_EQ(set.size(2), 9);
  // Cell (1, 2) (first axis fastest: index 1 + 3·2 = 7) has its centre at (1.5, 5).
  const Eigen::VectorXd f = set.evaluate(makeFeatureContext(context), vec({1.5, 5.0}));
  EXPECT_NEAR(f[7], 1.0, 1e-12);
  for (int j = 0; j < 9; ++j) {
    if (j != 7) {
      EXPECT_LT(f[j], f[7]);
    }
    EXPECT_GT(f[j], 0.0);
  }
  // One cell away along the first axis: exp(-½) (sigma = one cell).
  EXPECT_NEAR(f[6], std::exp(-0.5), 1e-12);
}

TEST_F(LearnedFeatures, PutdownAlignmentComparesTheGraspWithThePlansCurrentPutdown) {
  std::vector<PlanParameter> params(3);
  params[0].name = "bp_start";
  params[0].type = "base_pose";
  params[0].role = "base";
  params[0].fixed = params[0].assigned = true;
  params[0].value.values = Eigen::Vector3d(0.0, 0.0, 0.0);
  params[1].name = "gp_can1_left";
  params[1].type = "grasp_pose_left";
  params[1].role = "grasp";
  params[2].name = "pd_putdown_left";
  params[2].type = "putdown_pose_left";
  params[2].role = "place";
  params[2].value.values = Eigen::Vector3d(0.1, 0.0, 0.05);  // approaches along -x
  const std::vector<PlanStepInfo> ops =
      typedSteps({{"grasp", "left", "can1", "gp_can1_left", "bp_start"},
                  {"putdown", "left", "can1", "pd_putdown_left", "putdown", "bp_start"}},
                 {{"bp_start", 0}, {"gp_can1_left", 1}, {"pd_putdown_left", 2}});
  SampleContext context = graspContext();
  context.role = "grasp";
  context.parameters = &params;
  context.steps = &ops;
  context.index = 1;
  // Unassigned putdown: nothing to align with.
  EXPECT_EQ(feature("putdown_alignment", context, ring(0.0)), 0.0);
  params[2].assigned = true;
  EXPECT_NEAR(feature("putdown_alignment", context, ring(0.0)), 1.0, 1e-12);
  EXPECT_NEAR(feature("putdown_alignment", context, ring(M_PI)), -1.0, 1e-12);
  EXPECT_NEAR(feature("putdown_alignment", context, ring(M_PI / 2)), 0.0, 1e-12);
  // grasp_alignment is for putdowns: 0 on a grasp.
  EXPECT_EQ(feature("grasp_alignment", context, ring(0.0)), 0.0);
  // base_alignment: the robot stands at the origin, -x of the can; coming from its side is +1.
  EXPECT_NEAR(feature("base_alignment", context, ring(M_PI)), 1.0, 1e-9);
  EXPECT_NEAR(feature("base_alignment", context, ring(0.0)), -1.0, 1e-9);

  // The putdown sees the grasp.
  params[1].assigned = true;
  params[1].value.values = Eigen::Vector3d(0.0, 0.1, 0.0);  // grasp approaches along -y
  SampleContext putdown = graspContext();
  putdown.parameter = "pd_putdown_left";
  putdown.type = "putdown_pose_left";
  putdown.target = "putdown";
  putdown.role = "place";
  putdown.parameters = &params;
  putdown.steps = &ops;
  putdown.index = 2;
  EXPECT_NEAR(feature("grasp_alignment", putdown, ring(M_PI / 2)), 1.0, 1e-12);
  EXPECT_EQ(feature("putdown_alignment", putdown, ring(M_PI / 2)), 0.0);
}

TEST_F(LearnedFeatures, ANegativeApproachWeightSamplesAwayFromTheObstructions) {
  // The obstructions are on the -x side of can1: with θ_approach = -4 most grasps come from +x.
  const auto sampler = testing::makeLearned("{features: [obstruction_approach]}");
  const SampleContext context = graspContext();
  Rng rng(31);
  const auto fractionFromTheFront = [&] {
    int front = 0;
    for (int i = 0; i < 400; ++i) front += sampler->sample(context, rng).values[0] < 0.0 ? 1 : 0;
    return front / 400.0;
  };
  const double uniform = fractionFromTheFront();
  sampler->setTheta(context.type, vec({-4.0}));
  const double learned = fractionFromTheFront();
  EXPECT_NEAR(uniform, 0.5, 0.1);
  EXPECT_LT(learned, 0.25);
}

TEST_F(LearnedFeatures, WithoutSceneStateOrPlanTheContextFeaturesAreZero) {
  const SampleContext context = cubeContext();
  for (const char* name : {"obstruction_distance", "obstruction_approach", "putdown_alignment",
                           "grasp_alignment", "base_alignment"}) {
    EXPECT_EQ(feature(name, context, vec({0.1, -0.05, 0.02})), 0.0) << name;
  }
  EXPECT_GT(feature("target_distance", context, vec({0.1, -0.05, 0.02})), 0.0);
}

}  // namespace
}  // namespace refinery::learned
