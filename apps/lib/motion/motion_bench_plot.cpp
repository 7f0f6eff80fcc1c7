// times.svg of `refinery bench motion` (motion_bench.h): per family, the share of its
// problems solved within a planning time t, against t on a log axis — the curve planners
// are compared by on MotionBenchMaker.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "bench/bench_svg.h"
#include "motion/motion_bench.h"

namespace refinery::app {

using bench_svg::escape;
using bench_svg::num;
using bench_svg::svgOpening;
using bench_svg::systemColor;

std::string motionTimesSvg(const std::vector<MotionBenchRow>& rows, const std::string& title) {
  const double width = 860, height = 500;
  const double px = 80, py = 60, pw = 470, ph = 340;  // the plot area; the legend to its right
  std::vector<std::string> families;
  std::map<std::string, std::vector<double>> times;  // solved ones, by family
  std::map<std::string, std::size_t> counts;
  for (const MotionBenchRow& r : rows) {
    if (counts.count(r.family) == 0) families.push_back(r.family);
    ++counts[r.family];
    ++counts["all"];
    if (!r.solved) continue;
    times[r.family].push_back(std::max(r.time_s, 1e-7));
    times["all"].push_back(std::max(r.time_s, 1e-7));
  }
  families.push_back("all");
  double lo = 1e-3, hi = 1.0;
  if (!times["all"].empty()) {
    const auto [min, max] = std::minmax_element(times["all"].begin(), times["all"].end());
    lo = std::pow(10.0, std::floor(std::log10(*min)));
    hi = std::pow(10.0, std::ceil(std::log10(*max)));
    if (hi <= lo) hi = lo * 10.0;
  }
  auto sx = [&](double t) {
    return px + pw * (std::log10(t) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
  };
  auto sy = [&](double share) { return py + ph - ph * share; };

  std::ostringstream svg;
  svg << svgOpening(width, height, title);
  for (double d = lo; d <= hi * 1.0001; d *= 10.0) {
    const double x = sx(d);
    std::ostringstream label;
    label << d * 1000.0 << " ms";
    svg << "<line x1=\"" << num(x) << "\" y1=\"" << num(py) << "\" x2=\"" << num(x) << "\" y2=\""
        << num(py + ph) << "\" stroke=\"#ddd\"/>\n<text class=\"xtick\" x=\"" << num(x) << "\" y=\""
        << num(py + ph + 16) << "\" text-anchor=\"middle\" font-size=\"11\">" << escape(label.str())
        << "</text>\n";
  }
  for (int pct = 0; pct <= 100; pct += 25) {
    const double y = sy(pct / 100.0);
    svg << "<line x1=\"" << num(px) << "\" y1=\"" << num(y) << "\" x2=\"" << num(px + pw)
        << "\" y2=\"" << num(y) << "\" stroke=\"#eee\"/>\n<text class=\"ytick\" x=\"" << num(px - 6)
        << "\" y=\"" << num(y + 4) << "\" text-anchor=\"end\" font-size=\"11\">" << pct
        << "%</text>\n";
  }
  svg << "<rect x=\"" << num(px) << "\" y=\"" << num(py) << "\" width=\"" << num(pw)
      << "\" height=\"" << num(ph) << "\" fill=\"none\" stroke=\"#333\"/>\n"
      << "<text class=\"xlabel\" x=\"" << num(px + pw / 2) << "\" y=\"" << num(py + ph + 40)
      << "\" text-anchor=\"middle\" font-size=\"13\">planning time per query (log scale)</text>\n"
      << "<text class=\"ylabel\" x=\"" << num(px - 50) << "\" y=\"" << num(py + ph / 2)
      << "\" transform=\"rotate(-90 " << num(px - 50) << " " << num(py + ph / 2)
      << ")\" text-anchor=\"middle\" font-size=\"13\">problems solved within that time</text>\n";

  for (std::size_t f = 0; f < families.size(); ++f) {
    const std::string& family = families[f];
    std::vector<double> t = times[family];
    std::sort(t.begin(), t.end());
    const double n = static_cast<double>(counts[family]);
    const bool all = family == "all";
    const std::string color = all ? "#000" : systemColor(f);
    // A step line: up by 1/n at each solved problem's time.
    std::string points = num(px, 2) + "," + num(sy(0.0), 2);
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double x = sx(t[k]);
      points += " " + num(x, 2) + "," + num(sy(static_cast<double>(k) / n), 2) + " " + num(x, 2) +
                "," + num(sy(static_cast<double>(k + 1) / n), 2);
    }
    points += " " + num(px + pw, 2) + "," + num(sy(static_cast<double>(t.size()) / n), 2);
    svg << "<polyline class=\"family\" points=\"" << points << "\" fill=\"none\" stroke=\"" << color
        << "\" stroke-width=\"" << (all ? 2.5 : 1.5) << "\"><title>" << escape(family) << ": "
        << t.size() << " of " << counts[family] << " solved</title></polyline>\n";
    const double ly = py + 10 + 20 * static_cast<double>(f);
    svg << "<rect x=\"" << num(px + pw + 20) << "\" y=\"" << num(ly) << "\" width=\"14\" "
        << "height=\"4\" fill=\"" << color << "\"/>\n<text class=\"legend\" x=\""
        << num(px + pw + 40) << "\" y=\"" << num(ly + 6) << "\" font-size=\"12\">" << escape(family)
        << " (" << t.size() << "/" << counts[family] << ")</text>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace refinery::app
