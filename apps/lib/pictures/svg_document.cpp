#include "pictures/svg_document.h"

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "pictures/svg_style.h"

namespace refinery::app::detail::run_svg {

namespace {

using Vec2 = Eigen::Vector2d;

/// The run in one line: status, plan length, motion-planner calls, task plans, wall time.
std::string titleOf(const RunOutcome& outcome) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "%s  \xc2\xb7  plan of %zu steps  \xc2\xb7  %zu MP calls (%zu over all plans)  "
                "\xc2\xb7  %d task plan%s  \xc2\xb7  %.2f s",
                outcome.status == RunStatus::NotRun ? (outcome.solved ? "solved" : "not solved")
                                                    : toString(outcome.status),
                outcome.plan.size(), outcome.final_refinement.mp_calls,
                outcome.all_refinements.mp_calls, outcome.task_plans,
                outcome.task_plans == 1 ? "" : "s", outcome.wall_time_s);
  return buffer;
}

void writeDefs(SvgWriter& svg) {
  svg.open("defs");
  svg.leaf("style", {},
           ".label{font-family:sans-serif;font-size:11px;fill:#111;text-anchor:middle;"
           "paint-order:stroke;stroke:#fff;stroke-width:3px;stroke-linejoin:round}"
           ".title{font-family:sans-serif;font-size:15px;font-weight:bold;fill:#111}"
           ".subtitle{font-family:sans-serif;font-size:12px;fill:#333}"
           ".legend{font-family:sans-serif;font-size:11px;fill:#111}"
           ".badge{font-family:sans-serif;font-size:10px;font-weight:bold;fill:#fff;"
           "text-anchor:middle}");
  // One arrowhead per colour (SVG 1.1 markers cannot take the line's colour).
  std::vector<std::pair<std::string, std::string>> arrows = {{"grasp", kGraspColour},
                                                             {"putdown", kPutdownColour},
                                                             {"base", kBaseColour},
                                                             {"move", "#555555"}};
  for (const auto& p : kPhases) arrows.emplace_back(std::string("phase-") + p.phase, p.colour);
  arrows.emplace_back("phase-other", kOtherPhaseColour);
  for (const auto& [id, colour] : arrows) {
    svg.open("marker", {{"id", "arrow-" + id},
                        {"viewBox", "0 0 10 10"},
                        {"refX", "8"},
                        {"refY", "5"},
                        {"markerWidth", "4"},
                        {"markerHeight", "4"},
                        {"orient", "auto"}});
    svg.leaf("path", {{"d", "M 0 0 L 10 5 L 0 10 z"}, {"fill", colour}});
    svg.close();
  }
  svg.close();
}

/// The title, then the subtitle and the message lines.
void writeTitleBand(SvgWriter& svg, const std::vector<std::string>& notes,
                    const RunOutcome& outcome, const SvgRenderOptions& options) {
  svg.leaf("text", {{"x", svgNumber(kMargin)}, {"y", "24"}, {"class", "title"}}, titleOf(outcome));
  for (std::size_t i = 0; i < notes.size(); ++i) {
    svg.leaf("text",
             {{"x", svgNumber(kMargin)},
              {"y", svgNumber(24.0 + kLineHeight * (i + 1))},
              {"class", i == 0 && !options.subtitle.empty() ? "subtitle" : "subtitle message"}},
             notes[i]);
  }
}

/// The longest round length whose bar is at most 170 pixels.
double niceScaleLength(double pixels_per_metre) {
  double best = 0.01;
  for (const double l : {0.01, 0.02, 0.05, 0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0}) {
    if (l * pixels_per_metre <= 170.0) best = l;
  }
  return best;
}

std::string lengthText(double metres) {
  char buffer[32];
  if (metres < 1.0) {
    std::snprintf(buffer, sizeof buffer, "%g cm", metres * 100.0);
  } else {
    std::snprintf(buffer, sizeof buffer, "%g m", metres);
  }
  return buffer;
}

}  // namespace

void writeDocumentStart(SvgWriter& svg, const PictureLayout& layout, const RunOutcome& outcome,
                        const SvgRenderOptions& options) {
  const SvgView& view = layout.view;
  svg.raw("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  // The view's numbers let scripts map world points to pixels.
  svg.open("svg", {{"xmlns", "http://www.w3.org/2000/svg"},
                   {"width", svgNumber(layout.width)},
                   {"height", svgNumber(layout.height)},
                   {"viewBox", "0 0 " + svgNumber(layout.width) + " " + svgNumber(layout.height)},
                   {"data-scale", svgNumber(view.scale)},
                   {"data-origin-x", svgNumber(view.origin.x())},
                   {"data-origin-y", svgNumber(view.origin.y())},
                   {"data-orientation", "world x up, world y left"}});
  svg.leaf("title", {}, "refinery run: " + titleOf(outcome));
  writeDefs(svg);
  svg.leaf("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "#ffffff"}});
  svg.leaf("rect", {{"x", svgNumber(kMargin)},
                    {"y", svgNumber(layout.title_height)},
                    {"width", svgNumber(layout.draw_width)},
                    {"height", svgNumber(layout.draw_height)},
                    {"fill", "#fafafa"},
                    {"stroke", "#dddddd"}});
  writeTitleBand(svg, layout.notes, outcome, options);
}

void writeScaleBarAndAxes(SvgWriter& svg, Painter& paint, const PictureLayout& layout) {
  const double scale = layout.view.scale;
  const double bar = niceScaleLength(scale);
  const double bar_y = layout.title_height + layout.draw_height + 26;
  svg.open("g", {{"class", "scale-bar"}, {"data-length-m", svgNumber(bar)}});
  const Vec2 b0(kMargin + 4, bar_y);
  const Vec2 b1 = b0 + Vec2(bar * scale, 0);
  paint.line(b0, b1, {{"stroke", "#111111"}, {"stroke-width", "3"}});
  paint.line(b0 - Vec2(0, 5), b0 + Vec2(0, 5), {{"stroke", "#111111"}, {"stroke-width", "1.5"}});
  paint.line(b1 - Vec2(0, 5), b1 + Vec2(0, 5), {{"stroke", "#111111"}, {"stroke-width", "1.5"}});
  svg.leaf("text", {{"x", svgNumber(b1.x() + 8)}, {"y", svgNumber(bar_y + 4)}, {"class", "legend"}},
           lengthText(bar));
  svg.close();

  // World x points up the page and world y to the left.
  svg.open("g", {{"class", "axes"}});
  const Vec2 a0(kMargin + layout.draw_width - 30, bar_y + 10);
  paint.line(a0, a0 - Vec2(0, 28),
             {{"stroke", "#111111"}, {"stroke-width", "1.5"}, {"marker-end", "url(#arrow-move)"}});
  paint.line(a0, a0 - Vec2(28, 0),
             {{"stroke", "#111111"}, {"stroke-width", "1.5"}, {"marker-end", "url(#arrow-move)"}});
  svg.leaf("text",
           {{"x", svgNumber(a0.x() + 5)}, {"y", svgNumber(a0.y() - 20)}, {"class", "legend"}}, "x");
  svg.leaf("text",
           {{"x", svgNumber(a0.x() - 38)}, {"y", svgNumber(a0.y() + 4)}, {"class", "legend"}}, "y");
  svg.close();
}

}  // namespace refinery::app::detail::run_svg
