#include "pictures/svg_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "refinery/geometric_state.h"
#include "refinery/plan_steps.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"

namespace refinery::app::detail::run_svg {

namespace {

using Vec2 = Eigen::Vector2d;

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::vector<Footprint> outlineOf(const std::vector<PlacedShape>& shapes, const Pose& pose) {
  std::vector<Footprint> out;
  for (const auto& s : shapes) {
    Footprint f = footprintOf(s.shape, pose * s.origin);
    if (!f.empty()) out.push_back(std::move(f));
  }
  return out;
}

Role roleOf(const SceneBody& body, const std::vector<std::string>& targets) {
  switch (body.kind) {
    case BodyKind::Table: return Role::Table;
    case BodyKind::Fixed: return Role::Fixed;
    case BodyKind::Movable: break;
  }
  return contains(targets, body.name) ? Role::Target : Role::Obstruction;
}

/// The link whose collision boxes are the base's footprint: "base_link", or the first link
/// with geometry below the base group's last joint.
int baseLinkOf(const RobotModel& robot) {
  const int named = robot.linkIndex("base_link");
  if (named >= 0 && !robot.links()[named].collision.empty()) return named;
  if (!robot.hasGroup("base") || robot.group("base").variables.empty()) return -1;
  int link = robot.joints()[robot.variableJoint(robot.group("base").variables.back())].child_link;
  while (link >= 0 && robot.links()[link].collision.empty()) {
    int next = -1;
    for (const int j : robot.links()[link].child_joints) {
      if (robot.joints()[j].type == JointType::Fixed) {
        next = robot.joints()[j].child_link;
        break;
      }
    }
    link = next;
  }
  return link;
}

RobotPose robotPoseOf(const RobotModel& model, int base_link, const RobotState& state) {
  RobotPose r;
  const Pose& pose = state.linkPose(base_link);
  r.outline = outlineOf(model.links()[base_link].collision, pose);
  r.centre = pose.translation().head<2>();
  const Vec2 heading = pose.linear().col(0).head<2>();
  if (heading.norm() > 1e-9) r.heading = heading.normalized();
  double reach = 0.0;
  for (const auto& f : r.outline) {
    if (f.circle) reach = std::max(reach, (f.centre - r.centre).dot(r.heading) + f.radius);
    for (const auto& p : f.polygon) reach = std::max(reach, (p - r.centre).dot(r.heading));
  }
  if (reach > 0.0) r.reach = reach;
  return r;
}

/// The robot state at one waypoint of a trajectory.
RobotState stateAt(const Trajectory& t, const JointGroup& group, const Eigen::VectorXd& waypoint) {
  RobotState state = t.start->robot;
  state.setGroupPositions(group, waypoint);
  return state;
}

/// The point halfway along a polyline.
Vec2 halfway(const std::vector<Vec2>& points) {
  double total = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) total += (points[i] - points[i - 1]).norm();
  double left = 0.5 * total;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double segment = (points[i] - points[i - 1]).norm();
    if (segment >= left && segment > 0.0)
      return points[i - 1] + (points[i] - points[i - 1]) * (left / segment);
    left -= segment;
  }
  return points.front();
}

std::string valueText(const std::string& name, const Eigen::VectorXd& v) {
  std::string text = name + " = (";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%s%.3f", i == 0 ? "" : ", ", v[i]);
    text += buffer;
  }
  return text + ")";
}

MarkerDraw markerOf(const PlanParameter& p) {
  MarkerDraw m;
  m.name = p.name;
  m.value = valueText(p.name, p.value.values);
  const Eigen::VectorXd& v = p.value.values;
  if (p.role == roles::kBase) {
    m.kind = "base";
    m.at = (p.frame * Eigen::Vector3d(v[0], v[1], 0.0)).head<2>();
    if (p.fixed && v.size() >= 3) {  // where the robot starts: (x, y, theta) in the world
      m.toward = m.at + Vec2(std::cos(v[2]), std::sin(v[2]));
      m.has_toward = true;
    } else if (!p.fixed) {  // the base faces what it approaches (the frame's origin)
      m.toward = p.frame.translation().head<2>();
      m.has_toward = true;
    }
    return m;
  }
  const Eigen::Vector3d local(v[0], v[1], v.size() >= 3 ? v[2] : 0.0);
  m.at = (p.frame * local).head<2>();
  m.toward = p.frame.translation().head<2>();
  m.has_toward = true;
  if (p.role == roles::kGrasp) {
    m.kind = "grasp";
  } else if (p.role == roles::kPlace) {
    m.kind = "putdown";
  } else {
    m.kind = "other";
  }
  return m;
}

// ---- The collectors, one per kind of thing drawn; each adds to the scene's extent. ------

void collectBodies(const Scene& scene, const SceneState& initial,
                   const std::vector<std::string>& targets, RunScene& out) {
  for (const auto& body : scene.bodies()) {
    BodyDraw b;
    b.name = body.name;
    b.role = roleOf(body, targets);
    const Pose pose = body.kind == BodyKind::Movable ? initial.pose(body.name) : body.pose;
    if (body.kind == BodyKind::Table && body.surface) {
      // A table is drawn as its top, not as the union of its legs and slab.
      b.outline.push_back(rectangleFootprint(pose * body.surface->origin, body.surface->size));
    } else {
      b.outline = outlineOf(body.shapes, pose);
    }
    out.extent.add(b.outline);
    out.bodies.push_back(std::move(b));
  }
}

void collectRegions(const Scene& scene, const SvgRenderOptions& options, RunScene& out) {
  auto isGoal = [&](const std::string& region) { return contains(options.goal_regions, region); };
  // No stash regions named: every region but the goals is one.
  auto isStash = [&](const std::string& region) {
    if (isGoal(region)) return false;
    return options.stash_regions.empty() || contains(options.stash_regions, region);
  };
  for (const auto& region : scene.regions()) {
    RegionDraw r;
    r.name = region.name;
    r.role = isGoal(region.name) ? "goal" : isStash(region.name) ? "stash" : "other";
    r.outline = rectangleFootprint(region.pose, region.size);
    r.colour = region.color;
    out.extent.add(r.outline);
    out.regions.push_back(std::move(r));
  }
}

void collectRobotStartAndEnd(const RunOutcome& outcome, const RobotModel& robot, int base_link,
                             bool solved, RunScene& out) {
  out.robot_start = robotPoseOf(robot, base_link, outcome.initial_state->robot);
  out.extent.add(out.robot_start->outline);
  if (!solved) return;
  RobotPose end = robotPoseOf(robot, base_link, outcome.final_state->robot);
  // An end pose on top of the start one would only hide it.
  if ((end.centre - out.robot_start->centre).norm() > 0.01 ||
      end.heading.dot(out.robot_start->heading) < std::cos(0.02)) {
    out.extent.add(end.outline);
    out.robot_end = std::move(end);
  }
}

/// The step number of `action` in the plan; past the plan's end when it is not in it.
int stepOf(const RunOutcome& outcome, const std::string& action, std::size_t badges_so_far) {
  for (std::size_t i = 0; i < outcome.plan.size(); ++i) {
    if (outcome.plan[i].toString() == action) return static_cast<int>(i) + 1;
  }
  return static_cast<int>(badges_so_far) + 1;
}

/// A badge for the trajectory's step, unless the step has one already (on an earlier
/// motion) or the motion has no points.
void addBadge(const RunOutcome& outcome, const Trajectory& t, const std::vector<Vec2>& points,
              RunScene& out) {
  if (points.empty()) return;
  for (const auto& b : out.badges) {
    if (b.action == t.action) return;
  }
  out.badges.push_back({stepOf(outcome, t.action, out.badges.size()), t.action, halfway(points)});
}

void collectArmPath(const RunOutcome& outcome, const RobotModel& robot, const Trajectory& t,
                    const JointGroup& group, const ArmInfo& arm, RunScene& out) {
  const int tip = robot.linkIndex(arm.tip_link);
  if (tip < 0) return;
  PathDraw path{t.action, t.phase, arm.name, {}};
  for (const auto& w : t.waypoints) {
    path.points.push_back(stateAt(t, group, w).linkPose(tip).translation().head<2>());
    out.extent.add(path.points.back());
  }
  addBadge(outcome, t, path.points, out);
  out.paths.push_back(std::move(path));
}

void collectBasePath(const RunOutcome& outcome, const RobotModel& robot, int base_link,
                     const Trajectory& t, const JointGroup& group, RunScene& out) {
  std::vector<Vec2> centres;
  const std::size_t n = t.waypoints.size();
  // About five footprints between the ends (which the start and end poses show).
  const std::size_t every = std::max<std::size_t>(1, n / 6);
  for (std::size_t i = 0; i < n; ++i) {
    RobotPose pose = robotPoseOf(robot, base_link, stateAt(t, group, t.waypoints[i]));
    centres.push_back(pose.centre);
    out.extent.add(pose.outline);
    if (i % every == 0 && i > 0 && i + 1 < n) out.base_path_poses.push_back(std::move(pose));
  }
  addBadge(outcome, t, centres, out);
  out.base_paths.push_back(std::move(centres));
}

/// The trajectories of a solved run: an arm's as its tool frame's path, any other (the
/// base's) as the base's centre.
void collectMotions(const RunOutcome& outcome, const RobotModel& robot,
                    const std::vector<ArmInfo>& arms, int base_link, RunScene& out) {
  for (const Trajectory& t : outcome.trajectories) {
    if (t.start == nullptr || !robot.hasGroup(t.group) || t.waypoints.empty()) continue;
    const JointGroup& group = robot.group(t.group);
    if (const ArmInfo* arm = armOfGroup(arms, t.group); arm != nullptr) {
      collectArmPath(outcome, robot, t, group, *arm, out);
    } else if (base_link >= 0) {
      collectBasePath(outcome, robot, base_link, t, group, out);
    }
  }
}

void collectMarkers(const RunOutcome& outcome, RunScene& out) {
  for (const auto& p : outcome.parameters) {
    // A fixed value (where the robot starts) is the robot's start footprint already.
    if (p.fixed || !p.assigned || p.value.values.size() < 2) continue;
    out.markers.push_back(markerOf(p));
    out.extent.add(out.markers.back().at);
  }
}

void collectMoves(const RunOutcome& outcome, const std::vector<std::string>& targets,
                  RunScene& out) {
  const SceneState& initial = outcome.initial_state->scene;
  const GeometricState& final_state = *outcome.final_state;
  for (const auto& body : outcome.scene->bodies()) {
    if (body.kind != BodyKind::Movable) continue;
    const Pose from = initial.pose(body.name);
    const Pose to = final_state.scene.worldPose(body.name, &final_state.robot);
    if ((to.translation() - from.translation()).norm() < 0.005) continue;
    MoveDraw m{body.name, roleOf(body, targets), outlineOf(body.shapes, to),
               from.translation().head<2>(), to.translation().head<2>()};
    out.extent.add(m.outline);
    out.moves.push_back(std::move(m));
  }
}

}  // namespace

RunScene collectRunScene(const RunOutcome& outcome, const RobotModel& robot,
                         const std::vector<ArmInfo>& arms, const SvgRenderOptions& options) {
  const bool solved = outcome.solved && outcome.final_state != nullptr;
  RunScene out;
  collectBodies(*outcome.scene, outcome.initial_state->scene, options.target_objects, out);
  collectRegions(*outcome.scene, options, out);
  const int base_link = baseLinkOf(robot);
  if (base_link >= 0) collectRobotStartAndEnd(outcome, robot, base_link, solved, out);
  if (solved) collectMotions(outcome, robot, arms, base_link, out);
  collectMarkers(outcome, out);
  if (solved) collectMoves(outcome, options.target_objects, out);
  return out;
}

}  // namespace refinery::app::detail::run_svg
