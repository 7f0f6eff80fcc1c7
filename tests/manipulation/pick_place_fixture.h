#pragma once
// What the pick-place tests share: plugins made through the PluginLoader from the build
// tree only, pr2_lite, and the resources one refinement needs (built as
// the pick-place domain builds them), for tests that drive ManipulationPlan directly.

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "manipulation/manipulation_domain.h"
#include "manipulation/manipulation_plan.h"
#include "manipulation/robot_start.h"
#include "manipulation/scenarios.h"
#include "plugin_support.h"
#include "refinery/collision_world.h"
#include "refinery/error.h"
#include "refinery/inverse_kinematics.h"
#include "refinery/motion_planner.h"
#include "refinery/parameter_sampler.h"
#include "refinery/pipeline.h"
#include "refinery/plugin_loader.h"
#include "refinery/robot_model.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"
#include "test_support.h"

namespace refinery::test {

inline std::filesystem::path pr2LiteUrdf() {
  return sourceDir() / "examples/models/pr2_lite/pr2_lite.urdf";
}

/// How the generators start pr2_lite (robot_start.h): both arms untucked, torso 0.3.
inline const RobotStart& pr2LiteStart() {
  static const RobotStart start = [] {
    const auto robot = RobotModel::load(pr2LiteUrdf());
    return robotStart(GeneratorRobot{robot, findArms(*robot)});
  }();
  return start;
}

inline std::filesystem::path pickPlaceDomain() {
  return sourceDir() / "plugins/pick_place/pick_place.pddl";
}

/// The paper's table with can1 at (can_x, can_y) and the region "target" (12 cm square) at
/// (goal_x, goal_y); `extra` adds more; the robot at `base` with its arms untucked.
inline ManipulationProblem paperTableProblem(
    double can_x, double can_y, double goal_x = 0.80, double goal_y = -0.24,
    const std::function<void(SceneBuilder&)>& extra = nullptr,
    const Eigen::Vector3d& base = Eigen::Vector3d::Zero()) {
  const PaperTableLayout layout;
  SceneBuilder builder;
  addPaperTable(builder, layout);
  const Shape can = Shape::cylinder(layout.can_radius, layout.can_height);
  builder.addMovable("can1", can, builder.poseOn("table", can, can_x, can_y));
  builder.addRegionOn("target", "table", goal_x, goal_y, Eigen::Vector2d(0.12, 0.12));
  if (extra) extra(builder);
  builder.setRobotInit(sceneRobotInit(pr2LiteStart(), base));
  ManipulationProblem problem;
  problem.scene = builder.build();
  return problem;
}

/// The IK solvers of `arms` with the options the pick-place domain uses for feasibility.
inline std::map<std::string, IkSolver> feasibilityIk(const std::shared_ptr<const RobotModel>& robot,
                                                     const std::vector<ArmInfo>& arms) {
  std::map<std::string, IkSolver> ik;
  for (const auto& arm : arms)
    ik.emplace(arm.group, IkSolver(robot, arm.group, feasibilityIkOptions(arm)));
  return ik;
}

/// What `call` throws as a ConfigError, or "" when it throws nothing.
template <class Call>
std::string configErrorOf(Call&& call) {
  try {
    call();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// Creates plugin `name` of interface I with the YAML mapping `yaml` (`plugin:` added).
template <class I>
PluginPtr<I> makePlugin(PluginLoader& loader, const std::string& name, const std::string& yaml,
                        const std::shared_ptr<const RobotModel>& robot, const std::string& key_path,
                        std::uint64_t seed = 1) {
  PluginContext context;
  context.config_file = "test.yaml";
  context.key_path = key_path;
  context.robot = robot;
  context.seed = seed;
  YAML::Node config = YAML::Load(yaml);
  config["plugin"] = name;
  return loader.create<I>(name, config, context);
}

/// The robot, a collision world holding a problem's scene, the ompl planner, one sampler
/// plugin for every parameter type, and IK per arm: ManipulationResources for one
/// refinement of `problem`. Settings as the example configs use them.
class OperatorRig {
 public:
  explicit OperatorRig(const ManipulationProblem& problem, const std::string& sampler = "uniform",
                       const std::string& collision = "bullet", std::uint64_t seed = 1)
      : loader_(buildTreePlugins()) {
    robot_ = RobotModel::load(pr2LiteUrdf());
    arms_ = findArms(*robot_);
    world_ = makePlugin<CollisionWorld>(loader_, collision, "{padding: 0.004}", robot_,
                                        "plugins.collision_world", seed);
    planner_ = makePlugin<MotionPlanner>(loader_, "ompl", "{planner: RRTConnect, time_limit: 1.0}",
                                         robot_, "plugins.motion_planner", seed);
    sampler_ =
        makePlugin<ParameterSampler>(loader_, sampler, "{}", robot_, "plugins.samplers.pose", seed);
    initial_ = std::make_unique<GeometricState>(initialState(problem, robot_));
    populateCollisionWorld(initial_->scene, *world_);

    ik_ = feasibilityIk(robot_, arms_);

    resources_.robot = robot_;
    resources_.arms = arms_;
    resources_.world = world_.get();
    resources_.motion_planner = planner_.get();
    resources_.samplers["base_pose"] = sampler_.get();
    for (const auto& arm : arms_) {
      resources_.samplers["grasp_pose_" + arm.name] = sampler_.get();
      resources_.samplers["putdown_pose_" + arm.name] = sampler_.get();
    }
    // The pick_place domain's actions (its plugin gives the same table).
    resources_.actions = {{"move-base", OperatorKind::MoveBase},
                          {"grasp", OperatorKind::Grasp},
                          {"putdown", OperatorKind::PutdownInRegion}};
    resources_.rng = Rng(seed).fork("ik");
    resources_.ik = [this](const RobotState& state, const ArmInfo& arm, const Pose& target,
                           Rng& rng) -> std::optional<Eigen::VectorXd> {
      const IkResult result = ik_.at(arm.group).solve(target, state.positions(), rng);
      if (!result.solved()) return std::nullopt;
      RobotState solved = state;
      solved.setPositions(result.positions);
      return solved.groupPositions(state.model().group(arm.group));
    };
  }

  const std::shared_ptr<const RobotModel>& robot() const { return robot_; }
  const std::vector<ArmInfo>& arms() const { return arms_; }
  const GeometricState& initial() const { return *initial_; }
  const ManipulationResources& resources() const { return resources_; }
  CollisionWorld& world() { return *world_; }
  PluginLoader& loader() { return loader_; }

 private:
  PluginLoader loader_;
  std::shared_ptr<const RobotModel> robot_;
  std::vector<ArmInfo> arms_;
  PluginPtr<CollisionWorld> world_;
  PluginPtr<MotionPlanner> planner_;
  PluginPtr<ParameterSampler> sampler_;
  std::unique_ptr<GeometricState> initial_;
  std::map<std::string, IkSolver> ik_;
  ManipulationResources resources_;
};

/// A plan step from its PDDL text's parts.
inline PlanStep step(const std::string& action, std::vector<std::string> arguments) {
  return PlanStep{action, std::move(arguments)};
}

/// The index of the parameter named `symbol`, or -1.
inline int parameterNamed(const RefinementProblem& refinement, const std::string& symbol) {
  const auto& params = refinement.parameters();
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (params[i].name == symbol) return static_cast<int>(i);
  }
  return -1;
}

/// A value of a parameter (relative to its frame).
inline ParameterValue valueOf(std::initializer_list<double> values) {
  ParameterValue value;
  value.values.resize(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) value.values[i++] = v;
  return value;
}

}  // namespace refinery::test
