#pragma once
// What the run picture draws, in world coordinates (metres, world x and y): the scene's
// bodies and regions, the robot's base where it starts and ends and along its base paths,
// the tool-frame paths of the arm trajectories, the plan steps' badges, the last sampled
// parameter values and where the objects end up. Collected once from a RunOutcome, so
// that the view and every layer of the picture read the same plain data.
//
// Private to the pictures/svg_*.cpp files that make renderRunSvg (svg_render.h).

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "pictures/svg_render.h"
#include "pictures/top_view.h"

namespace refinery::app::detail::run_svg {

/// What a body is to the problem; picks its colour, class and legend entry.
enum class Role { Table, Target, Obstruction, Fixed };

struct BodyDraw {
  std::string name;
  Role role = Role::Obstruction;
  std::vector<Footprint> outline;
};

struct RegionDraw {
  std::string name;
  std::string role;  // "goal", "stash" or "other"
  Footprint outline;
  Eigen::Vector4d colour;
};

/// The robot base's footprint at one state.
struct RobotPose {
  std::vector<Footprint> outline;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d heading = Eigen::Vector2d::UnitX();
  double reach = 0.3;  // half the footprint's extent along the heading (for the tick)
};

/// The tool frame's path along one arm trajectory.
struct PathDraw {
  std::string action;
  std::string phase;
  std::string arm;
  std::vector<Eigen::Vector2d> points;
};

/// A plan step's number, on the middle of its first motion.
struct StepBadge {
  int step = 0;
  std::string action;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
};

/// A sampled parameter value: a dot (or a square for a base pose) with an arrow toward
/// what it refers to.
struct MarkerDraw {
  std::string kind;  // "grasp", "putdown", "base" or "other"
  std::string name;
  std::string value;  // "name = (x, y, ...)", the marker's tooltip
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  Eigen::Vector2d toward = Eigen::Vector2d::Zero();
  bool has_toward = false;
};

/// A movable object that ends somewhere else than it started.
struct MoveDraw {
  std::string name;
  Role role = Role::Obstruction;
  std::vector<Footprint> outline;  // where it ends
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  Eigen::Vector2d to = Eigen::Vector2d::Zero();
};

/// The axis-aligned bounds of world points and footprints (non-finite points ignored).
struct Extent {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
  void add(const Eigen::Vector2d& p) {
    if (!p.allFinite()) return;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void add(const Footprint& f) {
    if (f.circle) {
      add(f.centre - Eigen::Vector2d::Constant(f.radius));
      add(f.centre + Eigen::Vector2d::Constant(f.radius));
    }
    for (const auto& p : f.polygon) add(p);
  }
  void add(const std::vector<Footprint>& outline) {
    for (const auto& f : outline) add(f);
  }
  bool valid() const { return lo.x() <= hi.x() && lo.y() <= hi.y(); }
};

/// Everything the picture draws. The paths, base paths, end pose, badges and moves are
/// empty for an unsolved run; the robot poses are absent when the robot has no base
/// geometry.
struct RunScene {
  std::vector<BodyDraw> bodies;  // in the scene's order, tables among them
  std::vector<RegionDraw> regions;
  std::optional<RobotPose> robot_start;
  std::optional<RobotPose> robot_end;                    // only when the base moved
  std::vector<RobotPose> base_path_poses;                // a few footprints along the base paths
  std::vector<std::vector<Eigen::Vector2d>> base_paths;  // the base's centre per trajectory
  std::vector<PathDraw> paths;
  std::vector<StepBadge> badges;
  std::vector<MarkerDraw> markers;
  std::vector<MoveDraw> moves;
  Extent extent;  // of all the above, without padding
};

/// The drawing of `outcome`, which must have a scene and an initial state.
RunScene collectRunScene(const RunOutcome& outcome, const RobotModel& robot,
                         const std::vector<ArmInfo>& arms, const SvgRenderOptions& options);

}  // namespace refinery::app::detail::run_svg
