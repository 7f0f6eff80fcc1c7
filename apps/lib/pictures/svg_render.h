#pragma once
/// @file
/// A picture of one run, seen from above, as SVG text: the tables, the objects (the
/// domain's goal objects highlighted, the others in another colour), the fixed obstacles,
/// the regions, the robot's footprint where it starts and ends and along its base path,
/// the last sampled parameter values, the tool-frame paths of the arm trajectories (one
/// colour per phase) and where the objects end up; with a title, a legend and a scale
/// bar. `refinery run --svg FILE` writes it.
///
/// Orientation: world x points up the page and world y to the left, i.e. the scene as
/// seen from above and behind a robot at the origin facing +x (SVG's y axis grows
/// downwards, so svg_y = origin_y - scale * world_x and svg_x = origin_x - scale * world_y).
///
/// Every drawn scene body is a `<g class="body ..." data-name="NAME">`, every region a
/// `<g class="region ..." data-name="NAME">`, every arm trajectory one
/// `<path class="ee-path phase-PHASE" ...>`, so that tests and scripts can find them.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pictures/picture_hints.h"
#include "refinery/arms.h"
#include "refinery/domain.h"
#include "refinery/pipeline.h"
#include "refinery/robot_model.h"

namespace refinery::app {

struct SvgRenderOptions {
  /// Drawing scale; lowered when the scene would otherwise be wider or taller than
  /// `max_drawing_px`.
  double pixels_per_metre = 400.0;
  double max_drawing_px = 1000.0;
  /// A second title line, e.g. the config file and seed ("" for none).
  std::string subtitle;
  /// What the problem asks (PictureHints, from its goal): the objects drawn highlighted, the
  /// regions drawn in full colour and the regions drawn lighter. Empty stash_regions: every
  /// region but the goals.
  std::vector<std::string> target_objects{"can1"};
  std::vector<std::string> goal_regions{"target"};
  std::vector<std::string> stash_regions;
};

/// The options that draw a problem's goal objects, goal regions and spare regions as such.
SvgRenderOptions svgOptionsFor(const PictureHints& hints);

/// Where world points land in the picture (see the file comment for the orientation).
struct SvgView {
  double scale = 1.0;                                ///< pixels per metre
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< the pixel of world (0, 0)
  Eigen::Vector2d toSvg(const Eigen::Vector2d& world_xy) const {
    return {origin.x() - scale * world_xy.y(), origin.y() - scale * world_xy.x()};
  }
};

/// The SVG document of a run. Works for unsolved runs too: the scene, the robot where it
/// starts and the last parameter values, without paths. Throws Error when `outcome` has
/// no scene or initial state (a run that did not get as far as its problem).
std::string renderRunSvg(const RunOutcome& outcome, const RobotModel& robot,
                         const std::vector<ArmInfo>& arms, const SvgRenderOptions& options = {});

}  // namespace refinery::app
