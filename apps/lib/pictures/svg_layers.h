#pragma once
// The run picture's drawing, layer by layer from the bottom: tables, regions, the robot's
// base (start, along its paths, end), objects and obstacles, where objects end up, the
// parameter values' arrows, the tool-frame paths, the parameter values' dots, the plan
// step badges. Each layer is one `<g class="...">`.
//
// Private to the pictures/svg_*.cpp files that make renderRunSvg (svg_render.h).

#include "pictures/svg_painter.h"
#include "pictures/svg_scene.h"
#include "pictures/svg_writer.h"

namespace refinery::app::detail::run_svg {

/// Every layer of `scene`, through `paint` (which writes to `svg`).
void drawLayers(SvgWriter& svg, Painter& paint, const RunScene& scene);

}  // namespace refinery::app::detail::run_svg
