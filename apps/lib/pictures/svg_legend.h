#pragma once
// The run picture's legend: one entry per kind of thing the picture shows (and none for
// what it does not), in a box beside the drawing.
//
// Private to the pictures/svg_*.cpp files that make renderRunSvg (svg_render.h).

#include <string>
#include <vector>

#include "pictures/svg_render.h"
#include "pictures/svg_scene.h"
#include "pictures/svg_writer.h"

namespace refinery::app::detail::run_svg {

struct LegendEntry {
  std::string swatch;  // "fill", "circle", "line", "dashed", "square", "dot", "outline", "badge"
  std::string fill;
  std::string stroke;
  std::string text;
  double fill_opacity = 1.0;
};

/// The entries for what `scene` holds: bodies by role, regions by role, the robot, the
/// objects' end poses, the phases of the paths, the parameter kinds and the step badges.
std::vector<LegendEntry> legendEntries(const RunScene& scene, const SvgRenderOptions& options);

/// The legend box, its first row's swatch centred at about (x + 10, y).
void writeLegend(SvgWriter& svg, const std::vector<LegendEntry>& entries, double x, double y);

}  // namespace refinery::app::detail::run_svg
