#include "manipulation/manipulation_domain.h"

#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>

#include "manipulation/reach.h"
#include "manipulation/scenarios.h"
#include "manipulation/symbols.h"
#include "manipulation/validation.h"
#include "manipulation/world_sync.h"
#include "refinery/config.h"
#include "refinery/error.h"

namespace refinery {

namespace {

std::string readText(const std::filesystem::path& path, const ConfigReader& reader) {
  std::ifstream in(path);
  if (!in) reader.failAt("pddl", "cannot read the file " + path.string());
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

ManipulationTask::ManipulationTask(ManipulationProblem problem,
                                   std::shared_ptr<const RobotModel> robot,
                                   std::vector<ArmInfo> arms)
    : problem_(std::move(problem)),
      robot_(std::move(robot)),
      arms_(std::move(arms)),
      spellings_(pddlSpellings(problem_, arms_)) {}

void ManipulationTask::restoreNames(std::vector<PlanStep>& plan) const {
  respell(plan, spellings_);
}

std::vector<std::pair<std::string, std::vector<std::string>>> ManipulationTask::goalAtoms() const {
  std::vector<std::pair<std::string, std::vector<std::string>>> atoms;
  for (const auto& p : problem_.goal)
    atoms.push_back({"(at " + p.object + " " + p.region + ")", {p.object, p.region}});
  return atoms;
}

std::vector<std::string> ManipulationTask::explainNoPlan(
    const std::vector<std::string>& /*unreachable_goals*/,
    const std::vector<std::string>& facts) const {
  std::vector<std::string> lines;
  auto whyUnreachable = [&](const std::string& target) -> std::string {
    const auto it = problem_.unreachable.find(target);
    if (it == problem_.unreachable.end()) return "";
    const bool region = problem_.scene->findRegion(target) != nullptr;
    return std::string(region ? "region '" : "object '") + target + "': " + it->second;
  };
  for (const auto& [atom, targets] : goalAtoms()) {
    for (const auto& target : targets) {
      const std::string why = whyUnreachable(target);
      if (!why.empty()) lines.push_back(atom + ": " + why);
    }
  }
  // A failure fact whose blocker no arm can take away can never be undone.
  for (const auto& fact : facts) {
    std::istringstream words(fact.substr(fact.find('(') + 1));
    std::string predicate, blocker, pose, object;
    words >> predicate >> blocker >> pose >> object;
    if (predicate != "obstructs") continue;
    const std::string why = whyUnreachable(blocker);
    if (!why.empty())
      lines.push_back(fact + ": " + blocker + " is in the way of " + pose + ", and " + why);
  }
  return lines;
}

IkOptions feasibilityIkOptions(const ArmInfo& arm) {
  IkOptions options;
  options.tip_link = arm.tip_link;
  options.max_attempts = 6;
  options.position_tolerance = 1e-3;
  options.orientation_tolerance = 1e-2;
  return options;
}

GeometricState initialState(const ManipulationProblem& problem,
                            const std::shared_ptr<const RobotModel>& robot) {
  RobotState state(robot);
  problem.scene->applyRobotInit(state);
  return GeometricState{state, SceneState(problem.scene)};
}

GeometricState ManipulationTask::initialState() const {
  return refinery::initialState(problem_, robot_);
}

pddl::Problem ManipulationTask::pddlProblem() const {
  return pickPlacePddlProblem(problem_, arms_);
}

ManipulationDomain::ManipulationDomain(const YAML::Node& settings, const PluginContext& context,
                                       const BuiltinPddl& builtin, ActionOperators actions)
    : robot_(context.robot), actions_(std::move(actions)) {
  ConfigReader reader(settings, context.config_file, context.key_path);
  reader.require<std::string>("plugin");
  reader.allow("pddl");
  if (!robot_) throw ConfigError(context.key_path + ": the domain needs the run's robot");
  // Without a base group the problems have no base poses (reach.h sets fixed_base).
  const bool fixed_base = !robot_->hasGroup("base");
  pddl_text_ = fixed_base ? builtin.fixed_base : builtin.mobile;
  pddl_source_ = fixed_base ? builtin.fixed_base_name : builtin.mobile_name;
  if (reader.has("pddl")) {
    const auto path = reader.getPath("pddl", context.config_dir.string(), true);
    pddl_text_ = readText(path, reader);
    pddl_source_ = path.string();
  }
  arms_ = findArms(*robot_);
  readArmOverrides(reader);
  readBaseMotionArms(reader);
  readGrasps(reader);
  operator_settings_.base_square =
      reader.getPositive("base_square", operator_settings_.base_square);
  operator_settings_.posture_retries = static_cast<int>(
      reader.getInt("posture_retries", operator_settings_.posture_retries, 0, 100));
  operator_settings_.cartesian_step =
      reader.getPositive("cartesian_step", operator_settings_.cartesian_step, true);
  reader.finish();
  for (const auto& arm : arms_) {
    IkOptions arm_options = feasibilityIkOptions(arm);
    ik_.emplace(arm.group, IkSolver(robot_, arm.group, arm_options));
    // Reach is decided once per problem, and a target wrongly judged out of reach is
    // never offered: more restarts than a feasibility check.
    arm_options.max_attempts = 30;
    reach_ik_.emplace(arm.group, IkSolver(robot_, arm.group, arm_options));
  }
}

namespace {

// "+x", "x", "-z", ...: a signed axis of the tool frame.
std::optional<Eigen::Vector3d> axisNamed(const std::string& text) {
  std::string t = text;
  double sign = 1.0;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) {
    sign = t[0] == '-' ? -1.0 : 1.0;
    t = t.substr(1);
  }
  if (t.size() != 1 || t[0] < 'x' || t[0] > 'z') return std::nullopt;
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();
  axis[t[0] - 'x'] = sign;
  return axis;
}

}  // namespace

void ManipulationDomain::readArmOverrides(ConfigReader& reader) {
  if (!reader.has("arms")) {
    reader.allow("arms");
    return;
  }
  ConfigReader arms = reader.childReader("arms");
  for (ArmInfo& arm : arms_) {
    if (!arms.has(arm.name)) {
      arms.allow(arm.name);
      continue;
    }
    ConfigReader one = arms.childReader(arm.name);
    if (one.has("tool_frame")) {
      try {
        setToolFrame(arm, *robot_, one.require<std::string>("tool_frame"));
      } catch (const ModelError& e) {
        one.failAt("tool_frame", e.what());
      }
    }
    if (one.has("approach_axis")) {
      const auto axis = axisNamed(one.require<std::string>("approach_axis"));
      if (!axis) one.failAt("approach_axis", "expected one of +x, -x, +y, -y, +z, -z");
      arm.approach_axis = *axis;
    }
    one.finish();
  }
  arms.finish();  // an arm the robot does not have is an unknown key, listing the arms
}

void ManipulationDomain::readGrasps(ConfigReader& reader) {
  const auto kinds = reader.get<std::vector<std::string>>("grasps", {"side"});
  if (kinds.empty()) reader.failAt("grasps", "name at least one of: side, top");
  for (const std::string& kind : kinds) {
    if (kind != "side" && kind != "top")
      reader.failAt("grasps", "unknown grasp '" + kind + "' (grasps: side, top)");
  }
  if (std::find(kinds.begin(), kinds.end(), "side") == kinds.end())
    reader.failAt("grasps",
                  "side grasps cannot be turned off: a grasp value beside the object "
                  "is always a side grasp");
  operator_settings_.top_grasps = std::find(kinds.begin(), kinds.end(), "top") != kinds.end();
}

void ManipulationDomain::readBaseMotionArms(ConfigReader& reader) {
  if (!reader.has("base_motion_arms")) {
    reader.allow("base_motion_arms");
    return;
  }
  ConfigReader arms = reader.childReader("base_motion_arms");
  operator_settings_.tuck_states = readArmStates(arms, "free");
  operator_settings_.carry_states = readArmStates(arms, "holding");
  operator_settings_.tuck_only_when_needed =
      arms.getChoice("when", "always", {"always", "needed"}) == "needed";
  arms.finish();
}

std::map<std::string, std::string> ManipulationDomain::readArmStates(ConfigReader& arms,
                                                                     const std::string& key) const {
  // One name for every arm (pr2_lite's `tucked`), or one per arm group, as MoveIt's SRDFs
  // name them (`{left_arm: tuck_left_arm, right_arm: tuck_right_arm}`).
  std::map<std::string, std::string> states;
  const YAML::Node node = arms.node();
  if (arms.has(key) && node[key].IsMap()) {
    ConfigReader per_arm = arms.childReader(key);
    for (const ArmInfo& arm : arms_) {
      if (!per_arm.has(arm.group))
        per_arm.fail("name a group_state for every arm; '" + arm.group + "' has none");
      states[arm.group] = per_arm.require<std::string>(arm.group);
    }
    per_arm.finish();  // a group that is not an arm is an unknown key, listing the arms
  } else {
    const std::string state = arms.require<std::string>(key);
    for (const ArmInfo& arm : arms_) states[arm.group] = state;
  }
  for (const auto& [group, state] : states) {
    try {
      robot_->groupState(group, state);
    } catch (const ModelError&) {
      arms.failAt(key, "the robot's SRDF has no group_state '" + state + "' for the group '" +
                           group + "' (add <group_state name=\"" + state + "\" group=\"" + group +
                           "\"> with a value for each of its joints)");
    }
  }
  return states;
}

std::vector<ParameterTypeInfo> ManipulationDomain::parameterTypes() const {
  // What the values mean (manipulation_plan.h has the details): the samplers and pictures
  // read this and the parameters' roles.
  const std::vector<std::string> xyz{"x (m)", "y (m)", "z (m)"};
  std::vector<ParameterTypeInfo> types;
  if (robot_->hasGroup("base")) {
    types.push_back(
        {"base_pose",
         "",
         std::string(roles::kBase),
         "origin at the target's centre on the floor, world axes; the base faces the target",
         {"x (m)", "y (m)"}});
  }
  for (const auto& arm : arms_) {
    types.push_back({"grasp_pose_" + arm.name, "grasp_pose", std::string(roles::kGrasp),
                     "origin at the object's centre, world axes; the " + arm.name +
                         " tool frame's pre-grasp position",
                     xyz});
    types.push_back({"putdown_pose_" + arm.name, "putdown_pose", std::string(roles::kPlace),
                     "origin where the object's centre comes to rest, world axes; the " + arm.name +
                         " tool frame's pre-place position",
                     xyz});
  }
  return types;
}

std::vector<std::string> ManipulationDomain::planRoles() const {
  return {std::string(roles::kObject), std::string(roles::kGrasp), std::string(roles::kPlace),
          std::string(roles::kBase),   std::string(roles::kArm),   std::string(roles::kSupport)};
}

namespace {

/// A generator chose the arms' start states from the SRDF (robot_start.h). When the choice
/// puts the robot in self-collision (MoveIt's PR2 SRDF: its tuck states, the only ones it
/// has, collide under convex hulls), no run can start: a ConfigError at the problem that
/// says which states were used and what to add, instead of a run that ends at once.
void requireFreeGeneratedStart(const GeometricState& initial, CollisionWorld& world,
                               const ProblemSource& source) {
  const Scene& scene = initial.scene.scene();
  if (!scene.sourceFile().empty()) return;  // a scene file: its robot section is the user's
  world.setRobotState(initial.robot);
  CollisionReport report;
  if (!world.inCollision(&report)) return;
  std::vector<std::string> pairs;
  for (const Contact& c : report.contacts) {
    if (scene.bodyIndex(c.body_a) < 0 && scene.bodyIndex(c.body_b) < 0)
      pairs.push_back(c.body_a + " ~ " + c.body_b);
  }
  if (pairs.empty()) return;
  std::string states;
  for (const auto& [group, state] : scene.robotInit().group_states)
    states += (states.empty() ? "" : ", ") + group + " '" + state + "'";
  const std::string first_group = scene.robotInit().group_states.empty()
                                      ? std::string("ARM")
                                      : scene.robotInit().group_states.front().first;
  ConfigReader reader(source.settings, source.config_file, "problem");
  const std::string message =
      "the generated start is in self-collision (" + pairs.front() +
      (pairs.size() > 1 ? " and " + std::to_string(pairs.size() - 1) + " more pair(s)" : "") +
      ") with " + (states.empty() ? std::string("the arms at their neutral position") : states) +
      "; add a collision-free manipulation posture to the SRDF as <group_state "
      "name=\"untucked\" group=\"" +
      first_group + "\"> for every arm (check it with refinery robot URDF --state " + first_group +
      ":untucked), or name one with problem.arm_state";
  if (reader.has("arm_state")) reader.failAt("arm_state", message);
  reader.fail(message);
}

}  // namespace

void ManipulationDomain::decideReachOf(ManipulationProblem& problem, const ProblemSource& source,
                                       CollisionWorld& world) const {
  const GeometricState initial = initialState(problem, robot_);
  requirePddlNames(problem, arms_, nodeLocation(source.config_file, source.settings) + ": problem");
  populateCollisionWorld(initial.scene, world);
  requireFreeGeneratedStart(initial, world, source);
  ReachCheck check;
  check.arms = &arms_;
  check.ik = &reach_ik_;
  check.base_half_square = operator_settings_.base_square / 2;
  decideReach(problem, initial, world, check,
              nodeLocation(source.config_file, source.settings) + ": problem");
}

std::unique_ptr<DomainProblem> ManipulationDomain::makeProblem(const ProblemSource& source,
                                                               CollisionWorld& world) const {
  ManipulationProblem problem =
      problemFromConfig(source.settings, source.config_file, source.config_dir.string(),
                        source.seed, generatorRobot());
  decideReachOf(problem, source, world);
  return std::make_unique<ManipulationTask>(std::move(problem), robot_, arms_);
}

const ManipulationProblem& ManipulationDomain::problemOf(const DomainProblem& problem) const {
  const auto* task = dynamic_cast<const ManipulationTask*>(&problem);
  if (task == nullptr) throw Error("the pick-place domain was given another domain's problem");
  return task->problem();
}

void ManipulationDomain::syncToStart(const DomainProblem& problem, CollisionWorld& world) const {
  std::map<std::string, std::string> attached;
  detail::syncWorld(world, attached, problem.initialState(), arms_);
}

namespace {

/// What the manipulation domains keep beside a world: what they have attached there.
struct AttachmentMemo final : WorldMemo {
  std::shared_ptr<std::map<std::string, std::string>> attached =
      std::make_shared<std::map<std::string, std::string>>();
};

}  // namespace

ManipulationResources ManipulationDomain::resourcesFor(const BindContext& context) const {
  ManipulationResources resources;
  resources.robot = robot_;
  resources.arms = arms_;
  resources.world = context.world;
  resources.motion_planner = context.motion_planner;
  resources.samplers = context.samplers;
  resources.deadline = context.deadline;
  resources.rng = context.rng;
  resources.settings = operator_settings_;
  resources.actions = actions_;
  if (context.world_memo != nullptr) {
    // One record of what the world has attached, kept across the binds on that world.
    if (!*context.world_memo) *context.world_memo = std::make_unique<AttachmentMemo>();
    auto* memo = dynamic_cast<AttachmentMemo*>(context.world_memo->get());
    if (memo == nullptr) throw Error("the world's memo was made by another domain");
    resources.world_attachments = memo->attached;
  }
  const Deadline deadline = context.deadline;
  const std::map<std::string, IkSolver>* ik = &ik_;
  resources.ik = [ik, deadline](const RobotState& state, const ArmInfo& arm, const Pose& target,
                                Rng& ik_rng) -> std::optional<Eigen::VectorXd> {
    const IkResult result = ik->at(arm.group).solve(target, state.positions(), ik_rng, deadline);
    if (!result.solved()) return std::nullopt;
    RobotState solved = state;
    solved.setPositions(result.positions);
    return solved.groupPositions(state.model().group(arm.group));
  };
  return resources;
}

std::unique_ptr<BoundPlan> ManipulationDomain::bind(const DomainProblem& problem,
                                                    const std::vector<PlanStep>& plan,
                                                    const BindContext& context) const {
  // The refinement keeps a copy of the initial state and refers to the problem, which the
  // caller keeps alive (BoundPlan's contract).
  return std::make_unique<ManipulationPlan>(problemOf(problem), plan, problem.initialState(),
                                            resourcesFor(context));
}

TrajectoryValidation ManipulationDomain::validate(const DomainProblem& /*problem*/,
                                                  const std::vector<Trajectory>& trajectories,
                                                  CollisionWorld& world) const {
  return validateTrajectories(trajectories, world, arms_);
}

}  // namespace refinery
