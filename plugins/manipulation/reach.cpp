#include "manipulation/reach.h"

#include <algorithm>
#include <cmath>

#include "manipulation/world_sync.h"
#include "refinery/error.h"
#include "refinery/rng.h"

namespace refinery {

namespace {

struct Target {
  std::string name;
  bool goal = false;      ///< a goal object or goal region
  Eigen::Vector3d point;  ///< where the tool frame must get to (an object's centre, or the
                          ///< centre of an object standing in a region)
  bool region = false;
};

std::vector<Target> targetsOf(const ManipulationProblem& problem, const SceneState& state) {
  const Scene& scene = *problem.scene;
  std::vector<Target> out;
  double tallest = 0.0;
  for (const auto& name : scene.bodyNames(BodyKind::Movable)) {
    out.push_back(
        {name, !problem.goalRegionOf(name).empty(), state.pose(name).translation(), false});
    tallest = std::max(tallest, scene.body(name).bottom_offset);
  }
  std::vector<std::string> regions;
  for (const auto& p : problem.goal) regions.push_back(p.region);
  regions.insert(regions.end(), problem.stash_regions.begin(), problem.stash_regions.end());
  for (const auto& name : regions) {
    const SceneRegion& region = scene.region(name);
    out.push_back({name, problem.isGoalRegion(name),
                   region.pose.translation() + Eigen::Vector3d(0, 0, tallest), true});
  }
  return out;
}

/// Whether a contact involves something that cannot be cleared (a table or fixed body)
/// and the robot.
bool blockedByScenery(const CollisionReport& report, const Scene& scene) {
  for (const auto& c : report.contacts) {
    const int a = scene.bodyIndex(c.body_a);
    const int b = scene.bodyIndex(c.body_b);
    if ((a >= 0) == (b >= 0)) continue;  // robot-robot or scene-scene
    const int body = a >= 0 ? a : b;
    if (scene.bodies()[body].kind != BodyKind::Movable) return true;
  }
  return false;
}

class Reacher {
 public:
  Reacher(const GeometricState& initial, CollisionWorld& world, const ReachCheck& check)
      : initial_(initial), world_(world), check_(check), rng_(Rng(1).fork("reach")) {}

  /// Whether an arm reaches `target` with the robot as in `state`: an IK solution, which
  /// with `collision_free` touches no table or fixed body (movable objects can be cleared).
  /// With `arms_out`, every arm is tried and those that reach are added to it.
  bool reaches(const GeometricState& state, const Target& target, bool collision_free,
               std::set<std::string>* arms_out = nullptr) {
    const Scene& scene = state.scene.scene();
    const Eigen::Vector2d base = detail::basePose(state.robot).head<2>();
    const Eigen::Vector2d toward = target.point.head<2>() - base;
    const double facing = std::atan2(toward.y(), toward.x());
    for (int k = 0; k < check_.yaws; ++k) {
      // Headings from facing the target straight on outward, alternating sides.
      const int step = (k + 1) / 2;
      const double yaw = facing + (k % 2 == 0 ? 1 : -1) * step * (2 * M_PI / check_.yaws);
      for (const ArmInfo& arm : *check_.arms) {
        const Pose tool = detail::horizontalToolPose(target.point, yaw, arm.approach_axis);
        if (arms_out != nullptr && arms_out->count(arm.name) != 0) continue;
        const IkResult result = check_.ik->at(arm.group).solve(tool, state.robot.positions(), rng_);
        if (!result.solved()) continue;
        if (collision_free) {
          RobotState solved = state.robot;
          solved.setPositions(result.positions);
          world_.setRobotState(solved);
          CollisionReport report;
          if (world_.inCollision(&report) && blockedByScenery(report, scene)) continue;
        }
        if (arms_out == nullptr) return true;
        arms_out->insert(arm.name);
      }
      if (arms_out != nullptr && arms_out->size() == check_.arms->size()) break;
    }
    return arms_out != nullptr && !arms_out->empty();
  }

  /// Whether some collision-free base pose in the square around `target`, facing it, lets
  /// an arm reach it.
  bool reachableFromSomewhere(const Target& target) {
    const Scene& scene = initial_.scene.scene();
    const int n = std::max(2, check_.base_grid);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const double h = check_.base_half_square;
        const Eigen::Vector2d at =
            target.point.head<2>() +
            Eigen::Vector2d(-h + 2 * h * i / (n - 1), -h + 2 * h * j / (n - 1));
        const Eigen::Vector2d toward = target.point.head<2>() - at;
        GeometricState state = initial_;
        detail::setBasePose(state.robot,
                            Eigen::Vector3d(at.x(), at.y(), std::atan2(toward.y(), toward.x())));
        world_.setRobotState(state.robot);
        CollisionReport report;
        if (world_.inCollision(&report) && blockedByScenery(report, scene)) continue;
        if (reaches(state, target, /*collision_free=*/true)) return true;
      }
    }
    return false;
  }

 private:
  const GeometricState& initial_;
  CollisionWorld& world_;
  const ReachCheck& check_;
  Rng rng_;
};

}  // namespace

void decideReach(ManipulationProblem& problem, const GeometricState& initial, CollisionWorld& world,
                 const ReachCheck& check, const std::string& where) {
  std::map<std::string, std::string> attached;
  detail::syncWorld(world, attached, initial, *check.arms);
  Reacher reacher(initial, world, check);
  const bool has_base = initial.robot.model().hasGroup("base");
  problem.fixed_base = !has_base;
  problem.arms_reaching.clear();
  problem.base_targets.clear();
  problem.unreachable.clear();
  {
    // A robot that starts in collision with the scenery reaches nothing from there; that is
    // its own failure (the pipeline's start_in_collision), not the targets'.
    CollisionReport report;
    world.setRobotState(initial.robot);
    if (world.inCollision(&report) && blockedByScenery(report, initial.scene.scene())) return;
  }
  const std::string half_square = std::to_string(check.base_half_square).substr(0, 4);
  for (const Target& target : targetsOf(problem, initial.scene)) {
    std::set<std::string> arms;
    // Kinematic reach decides what the start offers: a collision-free IK solution with the
    // tool frame at a target's centre is a poor stand-in for a real grasp or putdown, which
    // comes in through the gaps (scenario 4's posts block every such solution of some
    // environments whose putdowns are fine).
    reacher.reaches(initial, target, /*collision_free=*/false, &arms);
    const bool from_start = !arms.empty();
    problem.arms_reaching[target.name] = std::move(arms);
    // With a base, a target that some base pose near it reaches gets one, even when every
    // arm reaches it from the start: reach at a target's centre from the start says little
    // of its real grasps and putdowns (a tower built on it grows out of the start's reach),
    // and whether the base moves there is the task planner's choice. A target some arm
    // reaches from the start needs no search for one (the start is such a pose).
    if (has_base && (from_start || reacher.reachableFromSomewhere(target))) {
      problem.base_targets.insert(target.name);
      continue;
    }
    if (from_start) continue;
    const std::string why =
        has_base ? "no arm reaches it from the start or from any collision-free base pose "
                   "within " +
                       half_square + " m of it without touching a table or fixed body"
                 : "no arm reaches it from the robot's start, and robot '" +
                       initial.robot.model().name() + "' has no base group to move";
    problem.unreachable[target.name] = why;
    // Another object or region out of reach is offered to no arm: it can only matter by
    // being in the way (and the explanation of a plan that needs it names it).
    if (!target.goal) continue;
    const std::string what = (target.region ? "region '" : "object '") + target.name + "'";
    if (!has_base) throw ConfigError(where + ": " + what + " is out of reach: " + why);
    throw ConfigError(where + ": " + what + " cannot be reached from anywhere: " + why);
  }
  world.setRobotState(initial.robot);
}

}  // namespace refinery
