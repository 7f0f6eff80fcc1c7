#pragma once
// Where things go on the run picture's page: the scale and origin of the world drawing,
// the drawing area, the title band above it, the legend beside it and the footer (scale
// bar, axes) below it.
//
//   +-------------------------------------------------+
//   | title, subtitle, message           (title band) |
//   | +----------------------------+  +------------+  |
//   | | the drawing                |  | legend     |  |
//   | +----------------------------+  +------------+  |
//   | scale bar                  axes       (footer)  |
//   +-------------------------------------------------+
//
// Private to the pictures/svg_*.cpp files that make renderRunSvg (svg_render.h).

#include <cstddef>
#include <string>
#include <vector>

#include "pictures/svg_render.h"
#include "pictures/svg_scene.h"

namespace refinery::app::detail::run_svg {

// Layout (pixels).
inline constexpr double kMargin = 16.0;
inline constexpr double kLineHeight = 18.0;  // of the title band
inline constexpr double kFooterHeight = 48.0;
inline constexpr double kLegendWidth = 230.0;
inline constexpr double kLegendRow = 18.0;
inline constexpr double kWorldPadding = 0.12;  // metres around everything drawn (room for labels)

struct PictureLayout {
  SvgView view;             // world x up, world y to the left
  double draw_width = 0.0;  // the drawing area, which starts at (kMargin, title_height)
  double draw_height = 0.0;
  double title_height = 0.0;  // the title band's
  double width = 0.0;         // the document's
  double height = 0.0;
  /// The title band's lines under the title: the subtitle (when there is one), then an
  /// unsolved run's message, wrapped to the page's width.
  std::vector<std::string> notes;
};

/// The page for a drawing of `extent` (world, unpadded; a metre around the origin when it
/// is empty) with `legend_rows` legend entries. The scale is options.pixels_per_metre, or
/// less when the drawing would be larger than options.max_drawing_px.
PictureLayout layoutPicture(Extent extent, std::size_t legend_rows, const RunOutcome& outcome,
                            const SvgRenderOptions& options);

}  // namespace refinery::app::detail::run_svg
