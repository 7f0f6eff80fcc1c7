#include "learning/training_curves.h"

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

std::vector<double> movingAverage(const std::vector<double>& values, int window) {
  std::vector<double> out;
  double sum = 0.0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    sum += values[i];
    if (i >= static_cast<std::size_t>(window)) sum -= values[i - window];
    out.push_back(sum / static_cast<double>(std::min<std::size_t>(i + 1, window)));
  }
  return out;
}

std::vector<double> meanOf(const std::vector<const std::vector<double>*>& series) {
  std::size_t longest = 0;
  for (const auto* s : series) longest = std::max(longest, s->size());
  std::vector<double> out;
  for (std::size_t i = 0; i < longest; ++i) {
    double sum = 0.0;
    int n = 0;
    for (const auto* s : series) {
      if (i >= s->size()) continue;
      sum += (*s)[i];
      ++n;
    }
    out.push_back(sum / n);
  }
  return out;
}

struct Panel {
  double x, y, w, h;
};

/// One panel: axes, a y range from 0 (or the lowest value, when negative) to a nice top,
/// and its lines.
void drawPanel(std::ostringstream& svg, const Panel& p, const std::string& label,
               const std::vector<std::pair<std::string, const std::vector<double>*>>& lines,
               bool unit_range) {
  double lo = 0.0, hi = unit_range ? 1.0 : 0.0;
  std::size_t episodes = 1;
  for (const auto& [name, values] : lines) {
    episodes = std::max(episodes, values->size());
    for (double v : *values) {
      lo = std::min(lo, v);
      if (!unit_range) hi = std::max(hi, v);
    }
  }
  if (!unit_range) hi = bench_svg::niceCeiling(std::max(hi, 1e-9));
  if (lo < 0.0) lo = -bench_svg::niceCeiling(-lo);
  auto sx = [&](double i) { return p.x + p.w * (episodes > 1 ? i / (episodes - 1.0) : 0.5); };
  auto sy = [&](double v) { return p.y + p.h - p.h * (v - lo) / (hi - lo); };
  svg << "<rect x=\"" << num(p.x) << "\" y=\"" << num(p.y) << "\" width=\"" << num(p.w)
      << "\" height=\"" << num(p.h) << "\" fill=\"none\" stroke=\"#333\"/>\n";
  const std::vector<double> ticks =
      lo < 0.0 ? std::vector<double>{lo, 0.0, hi} : std::vector<double>{lo, hi};
  for (double v : ticks) {
    svg << "<text class=\"ytick\" x=\"" << num(p.x - 4) << "\" y=\"" << num(sy(v) + 4)
        << "\" text-anchor=\"end\" font-size=\"10\">" << num(v, unit_range ? 1 : 0) << "</text>\n";
    if (v == 0.0 && lo < 0.0) {
      svg << "<line x1=\"" << num(p.x) << "\" y1=\"" << num(sy(0)) << "\" x2=\"" << num(p.x + p.w)
          << "\" y2=\"" << num(sy(0)) << "\" stroke=\"#ccc\"/>\n";
    }
  }
  svg << "<text class=\"xtick\" x=\"" << num(p.x + p.w) << "\" y=\"" << num(p.y + p.h + 13)
      << "\" text-anchor=\"end\" font-size=\"10\">" << episodes << " episodes</text>\n"
      << "<text class=\"panel\" x=\"" << num(p.x + 4) << "\" y=\"" << num(p.y - 5)
      << "\" font-size=\"12\">" << escape(label) << "</text>\n";
  for (std::size_t k = 0; k < lines.size(); ++k) {
    std::string points;
    const auto& values = *lines[k].second;
    for (std::size_t i = 0; i < values.size(); ++i)
      points += (points.empty() ? "" : " ") + num(sx(i), 1) + "," + num(sy(values[i]), 1);
    svg << "<polyline class=\"curve\" points=\"" << points << "\" fill=\"none\" stroke=\""
        << systemColor(k) << "\" stroke-width=\"1.6\"><title>" << escape(lines[k].first)
        << "</title></polyline>\n";
  }
}

}  // namespace

TrainingCurves trainingCurves(const std::vector<EpisodeRecord>& episodes) {
  const int window = kCurveWindow;
  std::vector<double> reward, calls, valid;
  for (const EpisodeRecord& e : episodes) {
    reward.push_back(e.reward);
    calls.push_back(static_cast<double>(e.mp_calls));
    valid.push_back(e.valid ? 1.0 : 0.0);
  }
  return {movingAverage(reward, window), movingAverage(calls, window),
          movingAverage(valid, window)};
}

TrainingCurves meanCurves(const std::vector<TrainingCurves>& curves) {
  std::vector<const std::vector<double>*> reward, calls, rate;
  for (const auto& c : curves) {
    reward.push_back(&c.reward);
    calls.push_back(&c.mp_calls);
    rate.push_back(&c.solve_rate);
  }
  return {meanOf(reward), meanOf(calls), meanOf(rate)};
}

std::string trainingCurvesSvg(
    const std::string& title, const std::vector<std::string>& rows,
    const std::vector<std::vector<std::pair<std::string, TrainingCurves>>>& lines) {
  const double panel_w = 240, panel_h = 120, left = 60, gap_x = 50, top = 70, gap_y = 60;
  const double width = left + 3 * panel_w + 2 * gap_x + 30;
  const double height = top + rows.size() * (panel_h + gap_y) + 30;
  std::ostringstream svg;
  svg << svgOpening(width, height, title);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double y = top + r * (panel_h + gap_y);
    std::vector<std::pair<std::string, const std::vector<double>*>> reward, calls, rate;
    for (const auto& [name, c] : lines[r]) {
      reward.emplace_back(name, &c.reward);
      calls.emplace_back(name, &c.mp_calls);
      rate.emplace_back(name, &c.solve_rate);
    }
    const std::string prefix = rows[r].empty() ? "" : rows[r] + ": ";
    drawPanel(svg, {left, y, panel_w, panel_h}, prefix + "reward R(\u03be)", reward, false);
    drawPanel(svg, {left + panel_w + gap_x, y, panel_w, panel_h}, "MP calls per episode", calls,
              false);
    drawPanel(svg, {left + 2 * (panel_w + gap_x), y, panel_w, panel_h},
              "episodes with a valid refinement", rate, true);
    // The legend of the row, under its panels.
    double lx = left;
    for (std::size_t k = 0; k < lines[r].size(); ++k) {
      svg << "<rect x=\"" << num(lx) << "\" y=\"" << num(y + panel_h + 20)
          << "\" width=\"12\" height=\"12\" fill=\"" << systemColor(k) << "\"/>\n"
          << "<text class=\"legend\" x=\"" << num(lx + 17) << "\" y=\"" << num(y + panel_h + 30)
          << "\" font-size=\"11\">" << escape(lines[r][k].first) << "</text>\n";
      lx += 30 + 7.0 * static_cast<double>(lines[r][k].first.size());
    }
  }
  svg << "<text x=\"" << num(left) << "\" y=\"" << num(height - 10)
      << "\" font-size=\"10\" fill=\"#555\">moving averages over the last " << kCurveWindow
      << " episodes</text>\n"
      << "</svg>\n";
  return svg.str();
}

}  // namespace refinery::app
