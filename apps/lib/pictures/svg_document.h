#pragma once
// The run picture's document around the drawing: the <svg> element with its size and view
// data, the <defs> (styles, arrowheads), the background, the title band, and the footer's
// scale bar and axes.
//
// Private to the pictures/svg_*.cpp files that make renderRunSvg (svg_render.h).

#include "pictures/svg_layout.h"
#include "pictures/svg_painter.h"
#include "pictures/svg_render.h"
#include "pictures/svg_writer.h"

namespace refinery::app::detail::run_svg {

/// The prolog, the open <svg> element, its <title> and <defs>, the background and the
/// drawing area's frame, and the title band. The caller draws the layers and closes the
/// <svg> element.
void writeDocumentStart(SvgWriter& svg, const PictureLayout& layout, const RunOutcome& outcome,
                        const SvgRenderOptions& options);

/// The scale bar (a round length) and the world axes' arrows, under the drawing.
void writeScaleBarAndAxes(SvgWriter& svg, Painter& paint, const PictureLayout& layout);

}  // namespace refinery::app::detail::run_svg
