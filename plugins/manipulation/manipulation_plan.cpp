#include "manipulation/manipulation_plan.h"

#include <set>

#include "manipulation/idle_arms.h"
#include "manipulation/operators.h"
#include "manipulation/symbols.h"
#include "manipulation/world_sync.h"
#include "refinery/error.h"

namespace refinery {

namespace {

constexpr double kPoseCubeHalf = 0.15;  // 30 cm cube (Chitnis et al. 2016, Sec. VI-A)

Bounds cube(int dimension, double half) {
  Bounds bounds;
  bounds.lower = Eigen::VectorXd::Constant(dimension, -half);
  bounds.upper = Eigen::VectorXd::Constant(dimension, half);
  return bounds;
}

Pose translation(const Eigen::Vector3d& p) {
  Pose pose = Pose::Identity();
  pose.translation() = p;
  return pose;
}

const ArmInfo& armNamed(const std::vector<ArmInfo>& arms, const std::string& name) {
  for (const auto& arm : arms) {
    if (arm.name == name) return arm;
  }
  throw Error("the plan uses arm '" + name + "', which the robot does not have");
}

/// Whether the step has its base pose as the last argument: `n` arguments with it, n - 1
/// without (the fixed-base domains have none).
bool requireArity(const PlanStep& step, std::size_t n) {
  if (step.arguments.size() != n && step.arguments.size() + 1 != n) {
    throw Error("plan step " + step.toString() + ": expected " + std::to_string(n) +
                " arguments (" + std::to_string(n - 1) + " without a base pose)");
  }
  return step.arguments.size() == n;
}

}  // namespace

struct ManipulationPlan::Cached {
  std::vector<Eigen::VectorXd> inputs;  // the operator's parameter values when planned
  std::uint64_t start_serial = 0;       // which result of the previous operator it started from
  std::uint64_t serial = 0;
  OperatorResult result;
};

ManipulationPlan::ManipulationPlan(const ManipulationProblem& problem,
                                   const std::vector<PlanStep>& plan, const GeometricState& initial,
                                   const ManipulationResources& resources)
    : BoundPlan(resources.samplers), problem_(problem), initial_(initial), resources_(resources) {
  BindingMemo memo;
  for (const PlanStep& step : plan) bindStep(step, memo);

  // Each parameter's feasibility is checked by the first operator that uses it.
  owner_.assign(params_.size(), -1);
  for (std::size_t op = 0; op < ops_.size(); ++op) {
    for (int p : ops_[op]->params()) {
      if (owner_[p] < 0) owner_[p] = static_cast<int>(op);
    }
  }
  cache_.resize(ops_.size());
  ik_solved_.resize(ops_.size(), false);
}

int ManipulationPlan::baseParameter(const std::string& symbol,
                                    const std::map<std::string, Eigen::Vector3d>& planned_rest) {
  const Scene& scene = *problem_.scene;
  if (symbol == startBaseSymbol()) {
    PlanParameter p;
    p.name = symbol;
    p.type = "base_pose";
    p.role = std::string(roles::kBase);
    p.target = "start";
    p.fixed = true;
    p.assigned = true;
    p.value.values = detail::basePose(initial_.robot);
    p.bounds.lower = p.bounds.upper = p.value.values;
    const int existing =
        parameterIndex(symbol, p.type, p.role, p.target, p.bounds, Pose::Identity());
    params_[existing] = p;
    return existing;
  }
  const std::string target = symbol.substr(3);
  Eigen::Vector3d centre;
  if (const auto planned = planned_rest.find(target); planned != planned_rest.end()) {
    centre = planned->second;  // an object the plan has moved: where it then stands
  } else if (scene.bodyIndex(target) >= 0) {
    centre = scene.body(target).pose.translation();
  } else {
    centre = scene.region(target).pose.translation();
  }
  centre.z() = 0.0;
  return parameterIndex(symbol, "base_pose", std::string(roles::kBase), target,
                        cube(2, resources_.settings.base_square / 2), translation(centre));
}

void ManipulationPlan::bindStep(const PlanStep& step, BindingMemo& memo) {
  const auto kind = resources_.actions.find(step.action);
  if (kind == resources_.actions.end()) {
    throw Error("plan step " + step.toString() + ": the domain has no operator for '" +
                step.action + "'");
  }
  PlanStepInfo info;
  info.action = step.action;
  switch (kind->second) {
    case OperatorKind::MoveBase: bindMoveBase(step, memo, info); break;
    case OperatorKind::Grasp: bindGrasp(step, memo, info); break;
    case OperatorKind::PutdownInRegion: bindPutdown(step, false, memo, info); break;
    case OperatorKind::PutdownOnObject: bindPutdown(step, true, memo, info); break;
  }
  steps_.push_back(std::move(info));
}

namespace {

/// Adds argument `i` of `step` to `info`, typed, with its role and parameter.
void addArgument(PlanStepInfo& info, const PlanStep& step, std::size_t i, const char* type,
                 std::string_view role, int param = -1) {
  info.arguments.push_back({step.arguments[i], type, std::string(role), param});
}

}  // namespace

void ManipulationPlan::bindMoveBase(const PlanStep& step, BindingMemo& memo, PlanStepInfo& info) {
  const std::string name = step.toString();
  if (!requireArity(step, 2)) throw Error("plan step " + name + ": expected 2 arguments");
  MoveBaseBinding b{baseParameter(step.arguments[0], memo.planned_rest),
                    baseParameter(step.arguments[1], memo.planned_rest)};
  addArgument(info, step, 0, "base_pose", "", b.from);
  addArgument(info, step, 1, "base_pose", roles::kBase, b.to);
  ops_.push_back(makeMoveBaseOperator(name, b));
}

void ManipulationPlan::bindGrasp(const PlanStep& step, BindingMemo& memo, PlanStepInfo& info) {
  const bool with_base = requireArity(step, 4);
  GraspBinding b;
  b.arm = armNamed(resources_.arms, step.arguments[0]);
  b.object = step.arguments[1];
  const SceneBody& body = problem_.scene->body(b.object);
  b.grasp = parameterIndex(step.arguments[2], parameterTypeOf(step.arguments[2], resources_.arms),
                           std::string(roles::kGrasp), b.object, cube(3, kPoseCubeHalf),
                           translation(body.pose.translation()));
  // Without a base pose in the plan (fixed base) the robot stands where it starts: -1.
  b.base = with_base ? baseParameter(step.arguments[3], memo.planned_rest) : -1;
  memo.last_grasp[b.arm.name + "/" + b.object] = b.grasp;
  addArgument(info, step, 0, "arm", roles::kArm);
  addArgument(info, step, 1, "obj", roles::kObject);
  addArgument(info, step, 2, "grasp_pose", roles::kGrasp, b.grasp);
  if (with_base) addArgument(info, step, 3, "base_pose", roles::kBase, b.base);
  ops_.push_back(makeGraspOperator(step.toString(), b));
}

void ManipulationPlan::bindPutdown(const PlanStep& step, bool onto_object, BindingMemo& memo,
                                   PlanStepInfo& info) {
  const Scene& scene = *problem_.scene;
  const bool with_base = requireArity(step, 5);
  PutdownBinding b;
  b.arm = armNamed(resources_.arms, step.arguments[0]);
  b.object = step.arguments[1];
  const SceneBody& body = scene.body(b.object);
  Eigen::Vector3d rest;
  std::string frame_target;
  if (!onto_object) {
    b.region = step.arguments[3];
    rest = scene.region(b.region).pose.translation() + Eigen::Vector3d(0, 0, body.bottom_offset);
    frame_target = b.region;
  } else {
    b.support = step.arguments[3];
    const SceneBody& below = scene.body(b.support);
    const auto planned = memo.planned_rest.find(b.support);
    const Eigen::Vector3d support =
        planned != memo.planned_rest.end() ? planned->second : below.pose.translation();
    rest = support + Eigen::Vector3d(0, 0, below.bottom_offset + body.bottom_offset);
    frame_target = b.support;
  }
  // Where the object comes to rest: the bounds of putdowns onto it, and their checks.
  memo.planned_rest[b.object] = rest;
  b.rest = rest;
  b.putdown = parameterIndex(step.arguments[2], parameterTypeOf(step.arguments[2], resources_.arms),
                             std::string(roles::kPlace), frame_target, cube(3, kPoseCubeHalf),
                             translation(rest));
  const auto grasp = memo.last_grasp.find(b.arm.name + "/" + b.object);
  b.grasp = grasp == memo.last_grasp.end() ? -1 : grasp->second;
  b.base = with_base ? baseParameter(step.arguments[4], memo.planned_rest) : -1;
  addArgument(info, step, 0, "arm", roles::kArm);
  addArgument(info, step, 1, "obj", roles::kObject);
  addArgument(info, step, 2, "putdown_pose", roles::kPlace, b.putdown);
  addArgument(info, step, 3, onto_object ? "obj" : "location", roles::kSupport);
  if (with_base) addArgument(info, step, 4, "base_pose", roles::kBase, b.base);
  ops_.push_back(makePutdownOperator(step.toString(), b));
}

ManipulationPlan::~ManipulationPlan() = default;

int ManipulationPlan::parameterIndex(const std::string& symbol, const std::string& type,
                                     const std::string& role, const std::string& target,
                                     const Bounds& bounds, const Pose& frame) {
  for (std::size_t i = 0; i < params_.size(); ++i) {
    if (params_[i].name == symbol) return static_cast<int>(i);
  }
  PlanParameter p;
  p.name = symbol;
  p.type = type;
  p.role = role;
  p.target = target;
  p.bounds = bounds;
  p.frame = frame;
  params_.push_back(p);
  return static_cast<int>(params_.size() - 1);
}

std::size_t ManipulationPlan::operatorCount() const {
  return ops_.size();
}
std::string ManipulationPlan::operatorName(std::size_t op) const {
  return ops_[op]->name();
}

std::vector<int> ManipulationPlan::operatorParameters(std::size_t op) const {
  std::vector<int> out;
  for (int p : ops_[op]->params()) {
    if (!params_[p].fixed) out.push_back(p);
  }
  return out;
}

SampleContext ManipulationPlan::sampleContext(int param) const {
  const PlanParameter& p = params_[param];
  SampleContext context;
  context.parameter = p.name;
  context.type = p.type;
  context.target = p.target;
  context.role = p.role;
  context.bounds = p.bounds;
  context.frame = p.frame;
  context.scene = problem_.scene.get();
  context.state = &initial_.scene;
  context.parameters = &params_;
  context.index = param;
  context.steps = &steps_;
  return context;
}

bool ManipulationPlan::feasible(int param) {
  return owner_[param] < 0 || ops_[owner_[param]]->feasible(param, params_, initial_, resources_,
                                                            *resources_.world_attachments);
}

const GeometricState& ManipulationPlan::startStateOf(std::size_t op) const {
  return op == 0 ? initial_ : cache_[op - 1]->result.end;
}

StepPlanning ManipulationPlan::planStep(std::size_t op) {
  if (op > 0 && (!cache_[op - 1] || !cache_[op - 1]->result.outcome.ok())) {
    throw Error("operator " + ops_[op]->name() + " was planned before its predecessor succeeded");
  }
  std::vector<Eigen::VectorXd> inputs;
  for (int p : ops_[op]->params()) inputs.push_back(params_[p].value.values);
  const std::uint64_t start_serial = op == 0 ? 0 : cache_[op - 1]->serial;
  auto& cached = cache_[op];
  StepPlanning planned;
  if (cached && cached->start_serial == start_serial && cached->inputs == inputs) {
    planned.outcome = cached->result.outcome;  // same inputs: the same motion, no new call
    planned.reused = true;
    return planned;
  }
  static thread_local std::uint64_t next_serial = 0;
  Operator& step = *ops_[op];
  auto& attached = *resources_.world_attachments;
  // An idle arm in the way of the working one, or of the base, moves back (idle_arms.h).
  OperatorResult result =
      step.arm() == nullptr || resources_.arms.size() > 1
          ? detail::applyClearingIdleArms(
                step, step.arm(),
                step.arm() == nullptr && op + 1 < ops_.size() ? ops_[op + 1]->arm() : nullptr,
                startStateOf(op), initial_, params_, resources_, attached)
          : step.apply(startStateOf(op), params_, resources_, attached);
  if (result.ik_solved) ik_solved_[op] = true;
  if (result.start_invalid && op > 0 && result.outcome.kind == StepOutcome::Kind::MotionFailure) {
    // Resampling this step's own parameters would never mend its start: blame the
    // parameters of the step that ended there (Algorithm 1 resamples those of a violation).
    result.outcome.kind = StepOutcome::Kind::PreconditionViolation;
    result.outcome.predicate = "(collision-free start)";
    result.outcome.violated_parameters = ops_[op - 1]->params();
  }
  cached = std::make_unique<Cached>(
      Cached{std::move(inputs), start_serial, ++next_serial, std::move(result)});
  const OperatorResult& fresh = cached->result;
  planned.outcome = fresh.outcome;
  planned.planner_calls = fresh.planner_calls;
  planned.planner_time_s = fresh.planner_time_s;
  planned.straight_checks = static_cast<std::size_t>(fresh.straight_checks);
  planned.collision_checks = fresh.collision_checks;
  return planned;
}

std::vector<Trajectory> ManipulationPlan::trajectories() const {
  std::vector<Trajectory> out;
  for (const auto& cached : cache_) {
    if (!cached) break;
    out.insert(out.end(), cached->result.trajectories.begin(), cached->result.trajectories.end());
  }
  return out;
}

const GeometricState& ManipulationPlan::finalState() const {
  return cache_.empty() || !cache_.back() ? initial_ : cache_.back()->result.end;
}

std::size_t ManipulationPlan::usesOfPose(const std::string& pose, int base) const {
  std::size_t uses = 0;
  for (const auto& other : ops_)
    uses += other->obstructionTarget(params_).first == pose && other->baseParameter() == base;
  return uses;
}

std::vector<std::string> ManipulationPlan::failureFacts(std::size_t op,
                                                        const StepOutcome& outcome) const {
  const auto [pose, object] = ops_[op]->obstructionTarget(params_);
  if (pose.empty()) return {};
  const int base = ops_[op]->baseParameter();
  const std::string out_of_reach =
      "(out-of-reach " + pose + (base >= 0 ? " " + params_[base].name : "") + ")";
  if (outcome.kind == StepOutcome::Kind::PreconditionViolation &&
      outcome.predicate.rfind("(ik-feasible ", 0) == 0) {
    // No IK solution for the pose from where the robot stands, after the refinement's
    // resamples: the plan must try it with another arm or from another base pose. Unless
    // this step had one for other values in this refinement and other steps use the pose
    // too: the fact is then false, and it would send every one of them around it
    // (hanoi_6's smallest disc, moved 32 times, fetched from a base pose of its own each
    // time: 7 of 20 seeds solved, 18 with this rule). The plan is refined again with
    // fresh samples instead. A pose of one step keeps the fact even so: a plan that takes
    // it with the other arm was the quicker way (blocks_08: median 4.5 s, 8.0 without).
    if (ik_solved_[op] && usesOfPose(pose, base) > 1) return {};
    return {out_of_reach};
  }
  const Scene& scene = *problem_.scene;
  std::set<std::string> blockers;
  bool robot_in_its_own_way = false;
  for (const auto& contact : outcome.collisions.contacts) {
    robot_in_its_own_way |=
        scene.bodyIndex(contact.body_a) < 0 && scene.bodyIndex(contact.body_b) < 0;
    for (const auto* body : {&contact.body_a, &contact.body_b}) {
      const int index = scene.bodyIndex(*body);
      if (index >= 0 && scene.bodies()[index].kind == BodyKind::Movable && *body != object)
        blockers.insert(*body);
    }
  }
  std::vector<std::string> facts;
  const std::vector<std::string> locations = problem_.locations();
  // Where the step started (unknown for a step not reached yet).
  const SceneState* step_start = op == 0 || cache_[op - 1] ? &startStateOf(op).scene : nullptr;
  for (const auto& blocker : blockers) {
    facts.push_back("(obstructs " + blocker + " " + pose + " " + object + ")");
    // Where the blocker stood in a location, putting it back there puts it in the way
    // again: without this memory a plan could take it away and put it straight back.
    const std::string at = step_start ? locationHolding(*step_start, blocker, locations) : "";
    if (!at.empty())
      facts.push_back("(obstructs-from " + blocker + " " + at + " " + pose + " " + object + ")");
  }
  // The arm meets the robot itself (the other arm at its start posture, where clearing it
  // cannot help): that pose is out of this arm's reach from there.
  if (facts.empty() && robot_in_its_own_way) facts.push_back(out_of_reach);
  return facts;
}

}  // namespace refinery
