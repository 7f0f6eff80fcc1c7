#include "bench/bench_plot.h"

#include <algorithm>
#include <sstream>

#include "bench/bench_svg.h"

namespace refinery::app {

namespace {

using bench_svg::escape;
using bench_svg::niceCeiling;
using bench_svg::num;
using bench_svg::svgOpening;
using bench_svg::systemColor;

const BenchTableRow* findRow(const std::vector<BenchTableRow>& rows, const std::string& system,
                             const BenchScenario& scenario) {
  for (const BenchTableRow& row : rows) {
    if (row.system == system && row.scenario == scenario) return &row;
  }
  return nullptr;
}

struct Panel {
  double x, y, width, height;
};

/// One panel of grouped bars; `value(row)` gives the bar (none: no bar) and `error(row)`
/// a whisker half-width.
template <class Value, class Error>
void drawPanel(std::ostringstream& svg, const BenchConfig& config,
               const std::vector<BenchTableRow>& rows, const Panel& panel, const std::string& label,
               double axis_max, Value value, Error error) {
  svg << "<g class=\"panel\">\n";
  svg << "<text x=\"" << num(panel.x + panel.width / 2) << "\" y=\"" << num(panel.y - 10)
      << "\" text-anchor=\"middle\" font-size=\"14\">" << escape(label) << "</text>\n";
  const int ticks = 5;
  for (int t = 0; t <= ticks; ++t) {
    const double v = axis_max * t / ticks;
    const double y = panel.y + panel.height - panel.height * t / ticks;
    svg << "<line x1=\"" << num(panel.x) << "\" y1=\"" << num(y) << "\" x2=\""
        << num(panel.x + panel.width) << "\" y2=\"" << num(y) << "\" stroke=\"#ddd\"/>\n";
    svg << "<text x=\"" << num(panel.x - 6) << "\" y=\"" << num(y + 4)
        << "\" text-anchor=\"end\" font-size=\"11\">" << num(v, axis_max < 10 ? 1 : 0)
        << "</text>\n";
  }
  const double group = panel.width / static_cast<double>(config.scenarios.size());
  const double bar = group * 0.8 / static_cast<double>(config.systems.size());
  for (std::size_t g = 0; g < config.scenarios.size(); ++g) {
    const BenchScenario& scenario = config.scenarios[g];
    const double gx = panel.x + group * static_cast<double>(g) + group * 0.1;
    const double lx = gx + group * 0.4, ly = panel.y + panel.height + 16;
    if (scenario.named()) {  // names are long and may be many: slanted, ending at the group
      svg << "<text x=\"" << num(lx) << "\" y=\"" << num(ly) << "\" transform=\"rotate(-40 "
          << num(lx) << " " << num(ly) << ")\" text-anchor=\"end\" font-size=\"10\">"
          << escape(scenario.label()) << "</text>\n";
    } else {
      svg << "<text x=\"" << num(lx) << "\" y=\"" << num(ly)
          << "\" text-anchor=\"middle\" font-size=\"12\">" << escape(scenario.label())
          << "</text>\n";
    }
    for (std::size_t s = 0; s < config.systems.size(); ++s) {
      const BenchTableRow* row = findRow(rows, config.systems[s].name, scenario);
      if (row == nullptr) continue;
      const std::optional<double> v = value(*row);
      if (!v) continue;
      const double h = panel.height * std::min(*v, axis_max) / axis_max;
      const double x = gx + bar * static_cast<double>(s);
      svg << "<rect class=\"bar\" x=\"" << num(x, 2) << "\" y=\""
          << num(panel.y + panel.height - h, 2) << "\" width=\"" << num(bar * 0.9, 2)
          << "\" height=\"" << num(h, 2) << "\" fill=\"" << systemColor(s) << "\"><title>"
          << escape(row->system) << ", " << escape(scenario.label()) << ": " << num(*v, 2)
          << "</title></rect>\n";
      const std::optional<double> e = error(*row);
      if (e && *e > 0.0) {
        const double cx = x + bar * 0.45;
        const double top =
            panel.y + panel.height - panel.height * std::min(*v + *e, axis_max) / axis_max;
        const double bottom =
            panel.y + panel.height - panel.height * std::max(*v - *e, 0.0) / axis_max;
        svg << "<line x1=\"" << num(cx, 2) << "\" y1=\"" << num(top, 2) << "\" x2=\"" << num(cx, 2)
            << "\" y2=\"" << num(bottom, 2) << "\" stroke=\"#333\"/>\n";
      }
    }
  }
  svg << "<line x1=\"" << num(panel.x) << "\" y1=\"" << num(panel.y + panel.height) << "\" x2=\""
      << num(panel.x + panel.width) << "\" y2=\"" << num(panel.y + panel.height)
      << "\" stroke=\"#333\"/>\n";
  svg << "</g>\n";
}

}  // namespace

std::string benchPlotSvg(const BenchConfig& config, const std::vector<BenchTableRow>& rows,
                         const std::string& title) {
  // Slanted scenario names need room below the panels.
  const bool named = std::any_of(config.scenarios.begin(), config.scenarios.end(),
                                 [](const BenchScenario& s) { return s.named(); });
  const double width = 1000, height = named ? 500 : 400;
  std::ostringstream svg;
  svg << svgOpening(width, height, title);

  double calls_max = 0.0;
  for (const BenchTableRow& row : rows) {
    if (row.avg_mp_calls)
      calls_max = std::max(calls_max, *row.avg_mp_calls + row.ci95_mp_calls.value_or(0.0));
  }
  drawPanel(
      svg, config, rows, Panel{60, 70, 400, 260}, "% solved", 100.0,
      [](const BenchTableRow& row) { return std::optional<double>(row.solved_pct); },
      [](const BenchTableRow&) { return std::optional<double>(); });
  drawPanel(
      svg, config, rows, Panel{560, 70, 400, 260}, "avg # MP calls, final refinement (95% CI)",
      niceCeiling(calls_max), [](const BenchTableRow& row) { return row.avg_mp_calls; },
      [](const BenchTableRow& row) { return row.ci95_mp_calls; });

  // Legend.
  double lx = 60;
  for (std::size_t s = 0; s < config.systems.size(); ++s) {
    svg << "<rect x=\"" << num(lx) << "\" y=\"" << height - 30
        << "\" width=\"14\" height=\"14\" fill=\"" << systemColor(s) << "\"/>\n"
        << "<text x=\"" << num(lx + 20) << "\" y=\"" << height - 18 << "\" font-size=\"13\">"
        << escape(config.systems[s].name) << "</text>\n";
    lx += 40 + 9.0 * static_cast<double>(config.systems[s].name.size());
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace refinery::app
