#include "bench/bench_ladder_plot.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "bench/bench_svg.h"

namespace refinery::app {

namespace {

using bench_svg::escape;
using bench_svg::num;
using bench_svg::svgOpening;
using bench_svg::systemColor;

/// The shortest text of an x value ("4", "2.5").
std::string xText(double x) {
  std::ostringstream text;
  text << x;
  return text.str();
}

}  // namespace

std::string benchLadderSvg(const BenchConfig& config, const std::vector<BenchLadderRow>& rows,
                           const std::string& title) {
  const double width = 760, height = 480;
  const double px = 90, py = 60, pw = 620, ph = 320;  // the plot area
  const std::vector<double>& xs = config.ladder.x;
  const double x_min = xs.empty() ? 0.0 : *std::min_element(xs.begin(), xs.end());
  const double x_max = xs.empty() ? 1.0 : *std::max_element(xs.begin(), xs.end());
  // Whole decades around the medians: a run of 0.3 s and one of 30 s both stay readable.
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (const BenchLadderRow& row : rows) {
    if (!row.median_wall_s || *row.median_wall_s <= 0.0) continue;
    const double v = std::log10(*row.median_wall_s);
    lo = any ? std::min(lo, v) : v;
    hi = any ? std::max(hi, v) : v;
    any = true;
  }
  int decade_lo = any ? static_cast<int>(std::floor(lo)) : -1;
  int decade_hi = any ? static_cast<int>(std::ceil(hi)) : 1;
  if (decade_hi <= decade_lo) decade_hi = decade_lo + 1;
  auto sx = [&](double x) {  // 20 px in from either end, so no point sits on the y axis
    return px + 20 + (pw - 40) * (x_max > x_min ? (x - x_min) / (x_max - x_min) : 0.5);
  };
  auto sy = [&](double seconds) {
    return py + ph - ph * (std::log10(seconds) - decade_lo) / (decade_hi - decade_lo);
  };

  std::ostringstream svg;
  svg << svgOpening(width, height, title);
  for (int d = decade_lo; d <= decade_hi; ++d) {
    const double y = sy(std::pow(10.0, d));
    svg << "<line x1=\"" << num(px) << "\" y1=\"" << num(y) << "\" x2=\"" << num(px + pw)
        << "\" y2=\"" << num(y) << "\" stroke=\"#ddd\"/>\n"
        << "<text class=\"ytick\" x=\"" << num(px - 6) << "\" y=\"" << num(y + 4)
        << "\" text-anchor=\"end\" font-size=\"11\">" << xText(std::pow(10.0, d)) << "</text>\n";
  }
  for (double x : xs) {
    svg << "<text class=\"xtick\" x=\"" << num(sx(x)) << "\" y=\"" << num(py + ph + 16)
        << "\" text-anchor=\"middle\" font-size=\"11\">" << xText(x) << "</text>\n";
  }
  svg << "<line x1=\"" << num(px) << "\" y1=\"" << num(py + ph) << "\" x2=\"" << num(px + pw)
      << "\" y2=\"" << num(py + ph) << "\" stroke=\"#333\"/>\n"
      << "<line x1=\"" << num(px) << "\" y1=\"" << num(py) << "\" x2=\"" << num(px) << "\" y2=\""
      << num(py + ph) << "\" stroke=\"#333\"/>\n"
      << "<text class=\"xlabel\" x=\"" << num(px + pw / 2) << "\" y=\"" << num(py + ph + 40)
      << "\" text-anchor=\"middle\" font-size=\"13\">" << escape(config.ladder.label) << "</text>\n"
      << "<text class=\"ylabel\" x=\"" << num(px - 55) << "\" y=\"" << num(py + ph / 2)
      << "\" transform=\"rotate(-90 " << num(px - 55) << " " << num(py + ph / 2)
      << ")\" text-anchor=\"middle\" font-size=\"13\">median wall time per run (s, log scale)"
      << "</text>\n";

  // One line per system through its medians, in the ladder's order; a scenario without a
  // median (no finished run) is left out of the line.
  for (std::size_t s = 0; s < config.systems.size(); ++s) {
    std::string points;
    std::ostringstream marks;
    for (const BenchLadderRow& row : rows) {
      if (row.system != config.systems[s].name || !row.median_wall_s || *row.median_wall_s <= 0.0)
        continue;
      const double x = sx(row.x), y = sy(*row.median_wall_s);
      points += (points.empty() ? "" : " ") + num(x, 2) + "," + num(y, 2);
      marks << "<circle cx=\"" << num(x, 2) << "\" cy=\"" << num(y, 2) << "\" r=\"3.5\" fill=\""
            << systemColor(s) << "\"><title>" << escape(row.system) << ", "
            << escape(row.scenario.label()) << " (" << escape(config.ladder.label) << " "
            << xText(row.x) << "): " << num(*row.median_wall_s, 3) << " s, "
            << num(row.solved_pct, 0) << "% solved</title></circle>\n";
    }
    svg << "<g class=\"system\">\n<polyline class=\"line\" points=\"" << points
        << "\" fill=\"none\" stroke=\"" << systemColor(s) << "\" stroke-width=\"2\"/>\n"
        << marks.str() << "</g>\n";
  }

  double lx = px;  // the legend, under the axis label
  for (std::size_t s = 0; s < config.systems.size(); ++s) {
    svg << "<rect x=\"" << num(lx) << "\" y=\"" << height - 30
        << "\" width=\"14\" height=\"14\" fill=\"" << systemColor(s) << "\"/>\n"
        << "<text class=\"legend\" x=\"" << num(lx + 20) << "\" y=\"" << height - 18
        << "\" font-size=\"13\">" << escape(config.systems[s].name) << "</text>\n";
    lx += 40 + 9.0 * static_cast<double>(config.systems[s].name.size());
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace refinery::app
