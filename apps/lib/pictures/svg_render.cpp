#include "pictures/svg_render.h"

#include <vector>

#include "pictures/svg_document.h"
#include "pictures/svg_layers.h"
#include "pictures/svg_layout.h"
#include "pictures/svg_legend.h"
#include "pictures/svg_painter.h"
#include "pictures/svg_scene.h"
#include "pictures/svg_writer.h"
#include "refinery/error.h"

// The picture is made in four steps, one file each: collect what to draw in world
// coordinates (svg_scene), lay out the page and the view (svg_layout), write the document
// around the drawing (svg_document, svg_legend) and draw the layers (svg_layers).

namespace refinery::app {

SvgRenderOptions svgOptionsFor(const PictureHints& hints) {
  SvgRenderOptions options;
  options.target_objects = hints.goal_objects;
  options.goal_regions = hints.goal_regions;
  options.stash_regions = hints.spare_regions;
  return options;
}

std::string renderRunSvg(const RunOutcome& outcome, const RobotModel& robot,
                         const std::vector<ArmInfo>& arms, const SvgRenderOptions& options) {
  using namespace detail::run_svg;
  if (outcome.scene == nullptr || outcome.initial_state == nullptr) {
    throw Error("cannot draw the run: it has no scene or initial state");
  }
  const RunScene scene = collectRunScene(outcome, robot, arms, options);
  // The legend's length sets the page's height when it is taller than the drawing.
  const std::vector<LegendEntry> legend = legendEntries(scene, options);
  const PictureLayout layout = layoutPicture(scene.extent, legend.size(), outcome, options);

  detail::SvgWriter svg;
  writeDocumentStart(svg, layout, outcome, options);
  Painter paint(svg, layout.view);
  drawLayers(svg, paint, scene);
  writeLegend(svg, legend, kMargin + layout.draw_width + kMargin + 8, layout.title_height + 14);
  writeScaleBarAndAxes(svg, paint, layout);
  svg.close();
  return svg.str();
}

}  // namespace refinery::app
