#include "pictures/svg_layout.h"

#include <algorithm>
#include <utility>

namespace refinery::app::detail::run_svg {

namespace {

using Vec2 = Eigen::Vector2d;

/// Words into lines of at most `width` characters, at most `max_lines` of them (the last
/// one ending in "..." when the text is longer).
std::vector<std::string> wrap(const std::string& text, std::size_t width, std::size_t max_lines) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t space = text.find(' ', i);
    const std::string word =
        text.substr(i, space == std::string::npos ? std::string::npos : space - i);
    i = space == std::string::npos ? text.size() : space + 1;
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  if (lines.size() > max_lines) {
    lines.resize(max_lines);
    std::string& last = lines.back();
    if (last.size() + 3 > width && width > 3) last.resize(width - 3);
    last += "...";
  }
  return lines;
}

/// The title band's lines under the title, for a page `width` pixels wide.
std::vector<std::string> notesOf(const RunOutcome& outcome, const SvgRenderOptions& options,
                                 double width) {
  // About 6.8 pixels a character at the subtitle's font size.
  const std::size_t chars_per_line =
      std::max<std::size_t>(60, static_cast<std::size_t>((width - 2 * kMargin) / 6.8));
  std::vector<std::string> notes;
  if (!options.subtitle.empty()) notes.push_back(options.subtitle);
  if (!outcome.solved && !outcome.message.empty()) {
    for (auto& line : wrap(outcome.message, chars_per_line, 3)) notes.push_back(std::move(line));
  }
  return notes;
}

}  // namespace

PictureLayout layoutPicture(Extent extent, std::size_t legend_rows, const RunOutcome& outcome,
                            const SvgRenderOptions& options) {
  if (!extent.valid()) {  // nothing at all: a metre around the origin
    extent.add(Vec2(-0.5, -0.5));
    extent.add(Vec2(0.5, 0.5));
  }
  extent.lo -= Vec2::Constant(kWorldPadding);
  extent.hi += Vec2::Constant(kWorldPadding);

  // World x up, world y to the left: the drawing is as wide as the extent's y range.
  PictureLayout layout;
  SvgView& view = layout.view;
  const Vec2 size = extent.hi - extent.lo;
  view.scale = std::min(options.pixels_per_metre, options.max_drawing_px / size.maxCoeff());
  layout.draw_width = size.y() * view.scale;
  layout.draw_height = size.x() * view.scale;

  const double legend_height = kLegendRow * legend_rows + 24.0;
  layout.width = kMargin + layout.draw_width + kMargin + kLegendWidth;
  layout.notes = notesOf(outcome, options, layout.width);
  layout.title_height = 24.0 + kLineHeight * layout.notes.size() + 22.0;
  // The extent's top left corner (largest x, largest y) at the drawing area's.
  view.origin =
      Vec2(kMargin + view.scale * extent.hi.y(), layout.title_height + view.scale * extent.hi.x());
  layout.height = layout.title_height + std::max(layout.draw_height, legend_height) + kFooterHeight;
  return layout;
}

}  // namespace refinery::app::detail::run_svg
