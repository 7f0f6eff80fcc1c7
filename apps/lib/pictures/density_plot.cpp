#include "pictures/density_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pictures/svg_writer.h"
#include "pictures/top_view.h"
#include "refinery/error.h"
#include "refinery/scene.h"

namespace refinery::app {

namespace {

using detail::Footprint;
using detail::SvgAttributes;
using detail::svgNumber;
using detail::SvgWriter;
using Vec2 = Eigen::Vector2d;

/// Colour ramp from pale yellow (low) to dark red (high), like a heat map.
std::string heatColour(double t) {
  t = std::clamp(t, 0.0, 1.0);
  static const double stops[][3] = {
      {255, 255, 229}, {254, 227, 145}, {254, 153, 41}, {217, 72, 1}, {127, 39, 4}};
  const double s = t * 4.0;
  const int i = std::min(3, static_cast<int>(s));
  const double f = s - i;
  char text[8];
  std::snprintf(text, sizeof(text), "#%02x%02x%02x",
                static_cast<int>(std::lround(stops[i][0] + f * (stops[i + 1][0] - stops[i][0]))),
                static_cast<int>(std::lround(stops[i][1] + f * (stops[i + 1][1] - stops[i][1]))),
                static_cast<int>(std::lround(stops[i][2] + f * (stops[i + 1][2] - stops[i][2]))));
  return text;
}

/// A generous estimate of a line's width in pixels: no font metrics here, so every
/// character counts as wide as an average one of DejaVu Sans (the usual sans-serif on
/// Linux), bold or not. UTF-8 continuation bytes do not count.
double textWidth(const std::string& text, double font_px, bool bold) {
  std::size_t characters = 0;
  for (const char c : text) characters += (static_cast<unsigned char>(c) & 0xc0u) != 0x80u;
  return static_cast<double>(characters) * font_px * (bold ? 0.66 : 0.6);
}

std::string pointsOf(const std::vector<Vec2>& points) {
  std::string text;
  for (const auto& p : points) {
    text += (text.empty() ? "" : " ") + svgNumber(p.x()) + "," + svgNumber(p.y());
  }
  return text;
}

Eigen::VectorXd pointAt(const Bounds& b, double u, double v, double w) {
  Eigen::VectorXd x = 0.5 * (b.lower + b.upper);
  x[0] = b.lower[0] + u * (b.upper[0] - b.lower[0]);
  x[1] = b.lower[1] + v * (b.upper[1] - b.lower[1]);
  if (x.size() >= 3) x[2] = b.lower[2] + w * (b.upper[2] - b.lower[2]);
  return x;
}

/// World (x, y) of a point of the bounds' frame at its horizontal axes.
Vec2 worldXy(const Pose& frame, double x, double y) {
  const Eigen::Vector3d p = frame * Eigen::Vector3d(x, y, 0.0);
  return {p.x(), p.y()};
}

/// The page's geometry, shared by the heading, every panel and the colour key.
struct DensityLayout {
  Vec2 hi;             ///< the world window's upper corner (the panels' origin)
  double scale = 0.0;  ///< pixels per metre
  double header = 0.0;
  double panel_header = 40.0;
  double gap = 16.0;
  double legend = 22.0;  ///< the colour key under the panels
  double width = 0.0;
  double height = 0.0;
};

DensityLayout layoutOf(const SampleContext& context, std::size_t panel_count,
                       const DensityPlotOptions& options) {
  // The world window: the bounds' corners plus a margin.
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (double u : {0.0, 1.0}) {
    for (double v : {0.0, 1.0}) {
      const Eigen::VectorXd x = pointAt(context.bounds, u, v, 0.5);
      const Vec2 p = worldXy(context.frame, x[0], x[1]);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  lo -= Vec2::Constant(options.margin_m);
  hi += Vec2::Constant(options.margin_m);
  const double span = std::max(hi.x() - lo.x(), hi.y() - lo.y());
  DensityLayout layout;
  layout.hi = hi;
  layout.scale = options.panel_px / span;
  layout.header = options.subtitle.empty() ? 40.0 : 58.0;
  // Wide enough for the title, the subtitle and the colour key even with a single panel.
  const std::string title = options.title.empty() ? "density of " + context.type : options.title;
  layout.width = std::max({560.0, panel_count * (options.panel_px + layout.gap) + layout.gap,
                           2.0 * layout.gap + textWidth(title, 16.0, true),
                           2.0 * layout.gap + textWidth(options.subtitle, 12.0, false)});
  layout.height =
      layout.header + layout.panel_header + options.panel_px + layout.gap + 24.0 + layout.legend;
  return layout;
}

/// Opens the document (left open for the panels) and writes its title lines.
void openDocument(SvgWriter& svg, const SampleContext& context, const DensityPlotOptions& options,
                  const DensityLayout& layout) {
  svg.raw("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  svg.open("svg", {{"xmlns", "http://www.w3.org/2000/svg"},
                   {"width", svgNumber(layout.width)},
                   {"height", svgNumber(layout.height)},
                   {"viewBox", "0 0 " + svgNumber(layout.width) + " " + svgNumber(layout.height)},
                   {"font-family", "sans-serif"}});
  svg.leaf("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "#ffffff"}});
  svg.leaf(
      "text",
      {{"x", svgNumber(layout.gap)}, {"y", "24"}, {"font-size", "16"}, {"font-weight", "bold"}},
      options.title.empty() ? "density of " + context.type : options.title);
  if (!options.subtitle.empty())
    svg.leaf("text",
             {{"x", svgNumber(layout.gap)}, {"y", "44"}, {"font-size", "12"}, {"fill", "#555"}},
             options.subtitle);
}

/// The current pose of a body: movable ones from the context's state, when it has one.
Pose poseOf(const SampleContext& context, const SceneBody& body) {
  if (body.kind == BodyKind::Movable && context.state != nullptr)
    return context.state->pose(body.name);
  return body.pose;
}

/// One panel's square on the page, so that its layers need not repeat the projection.
class PanelCanvas {
 public:
  PanelCanvas(SvgWriter& svg, const SampleContext& context, const DensityLayout& layout,
              double left, double top)
      : svg_(svg),
        context_(context),
        hi_(layout.hi),
        scale_(layout.scale),
        left_(left),
        top_(top) {}

  SvgWriter& svg() const { return svg_; }
  double scale() const { return scale_; }

  /// World x up the page, world y to the left (as in the run picture).
  Vec2 toSvg(const Vec2& w) const {
    return Vec2(left_ + (hi_.y() - w.y()) * scale_, top_ + (hi_.x() - w.x()) * scale_);
  }

  /// The page position of the bounds' point (u, v) at the third axis' midpoint.
  Vec2 boundsPoint(double u, double v) const {
    const Eigen::VectorXd x = pointAt(context_.bounds, u, v, 0.5);
    return toSvg(worldXy(context_.frame, x[0], x[1]));
  }

  void footprint(const Footprint& f, const SvgAttributes& style, const std::string& cls,
                 const std::string& name) const {
    SvgAttributes attributes{{"class", cls}, {"data-name", name}};
    attributes.insert(attributes.end(), style.begin(), style.end());
    if (f.circle) {
      const Vec2 c = toSvg(f.centre);
      attributes.insert(attributes.begin(), {{"cx", svgNumber(c.x())},
                                             {"cy", svgNumber(c.y())},
                                             {"r", svgNumber(f.radius * scale_)}});
      svg_.leaf("circle", attributes);
    } else {
      std::vector<Vec2> points;
      for (const auto& p : f.polygon) points.push_back(toSvg(p));
      attributes.insert(attributes.begin(), {"points", pointsOf(points)});
      svg_.leaf("polygon", attributes);
    }
  }

 private:
  SvgWriter& svg_;
  const SampleContext& context_;
  Vec2 hi_;
  double scale_;
  double left_;
  double top_;
};

void drawTables(const PanelCanvas& canvas, const SampleContext& context) {
  for (const auto& body : context.scene->bodies()) {
    if (body.kind != BodyKind::Table) continue;
    const Pose pose = poseOf(context, body);
    if (body.surface) {
      canvas.footprint(detail::rectangleFootprint(pose * body.surface->origin, body.surface->size),
                       {{"fill", "#efe6d2"}, {"stroke", "#a89770"}}, "table", body.name);
    }
  }
}

void drawRegions(const PanelCanvas& canvas, const Scene& scene) {
  for (const auto& region : scene.regions()) {
    canvas.footprint(detail::rectangleFootprint(region.pose, region.size),
                     {{"fill", "none"}, {"stroke", "#d62728"}, {"stroke-dasharray", "4 3"}},
                     "region", region.name);
  }
}

void drawCells(const PanelCanvas& canvas, const DensityGrid& grid) {
  const int cells0 = static_cast<int>(grid.values.rows());
  const int cells1 = static_cast<int>(grid.values.cols());
  for (int i = 0; i < cells0; ++i) {
    for (int j = 0; j < cells1; ++j) {
      std::vector<Vec2> corners;
      for (const auto& [du, dv] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
        corners.push_back(canvas.boundsPoint(double(i + du) / cells0, double(j + dv) / cells1));
      }
      canvas.svg().leaf("polygon", {{"class", "cell"},
                                    {"points", pointsOf(corners)},
                                    {"fill", heatColour(grid.values(i, j))},
                                    {"fill-opacity", "0.85"}});
    }
  }
}

/// Everything but the tables: fixed bodies, the target and the obstructions.
void drawBodies(const PanelCanvas& canvas, const SampleContext& context) {
  for (const auto& body : context.scene->bodies()) {
    if (body.kind == BodyKind::Table) continue;
    const bool target = body.name == context.target;
    const SvgAttributes style =
        body.kind == BodyKind::Fixed ? SvgAttributes{{"fill", "#333333"}, {"stroke", "#000000"}}
        : target
            ? SvgAttributes{{"fill", "#ffb000"}, {"stroke", "#7a4a00"}, {"stroke-width", "2"}}
            : SvgAttributes{{"fill", "#8fb8e0"}, {"stroke", "#2c5d8f"}, {"stroke-width", "1.5"}};
    const std::string cls = body.kind == BodyKind::Fixed ? "body fixed"
                            : target                     ? "body movable target"
                                                         : "body movable obstruction";
    const Pose pose = poseOf(context, body);
    for (const auto& s : body.shapes) {
      const Footprint f = detail::footprintOf(s.shape, pose * s.origin);
      if (!f.empty()) canvas.footprint(f, style, cls, body.name);
    }
  }
}

void drawBoundsOutline(const PanelCanvas& canvas) {
  std::vector<Vec2> outline;
  for (const auto& [u, v] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
    outline.push_back(canvas.boundsPoint(u, v));
  }
  canvas.svg().leaf("polygon", {{"class", "bounds"},
                                {"points", pointsOf(outline)},
                                {"fill", "none"},
                                {"stroke", "#333"},
                                {"stroke-width", "1"}});
}

void drawPanelTitle(SvgWriter& svg, const DensityPanel& panel, double left,
                    const DensityLayout& layout) {
  svg.leaf("text",
           {{"x", svgNumber(left)},
            {"y", svgNumber(layout.header + 16)},
            {"font-size", "13"},
            {"font-weight", "bold"}},
           panel.title);
  if (!panel.note.empty())
    svg.leaf("text",
             {{"x", svgNumber(left)},
              {"y", svgNumber(layout.header + 32)},
              {"font-size", "11"},
              {"fill", "#555"}},
             panel.note);
}

/// The scene and the density, clipped to the panel's square.
void drawClippedView(const PanelCanvas& canvas, const SampleContext& context,
                     const DensityPanel& panel, const std::string& clip, double left, double top,
                     double size) {
  SvgWriter& svg = canvas.svg();
  svg.open("clipPath", {{"id", clip}});
  svg.leaf("rect", {{"x", svgNumber(left)},
                    {"y", svgNumber(top)},
                    {"width", svgNumber(size)},
                    {"height", svgNumber(size)}});
  svg.close();
  svg.open("g", {{"clip-path", "url(#" + clip + ")"}});
  svg.leaf("rect", {{"x", svgNumber(left)},
                    {"y", svgNumber(top)},
                    {"width", svgNumber(size)},
                    {"height", svgNumber(size)},
                    {"fill", "#f7f7f7"}});
  // Tables under the density, objects on top of it.
  drawTables(canvas, context);
  drawRegions(canvas, *context.scene);
  drawCells(canvas, panel.grid);
  drawBodies(canvas, context);
  drawBoundsOutline(canvas);
  svg.close();  // clipped group
}

/// The panel's border and a 10 cm scale bar under it.
void drawPanelFrame(const PanelCanvas& canvas, const DensityGrid& grid, double left, double top,
                    double size) {
  SvgWriter& svg = canvas.svg();
  svg.leaf("rect", {{"x", svgNumber(left)},
                    {"y", svgNumber(top)},
                    {"width", svgNumber(size)},
                    {"height", svgNumber(size)},
                    {"fill", "none"},
                    {"stroke", "#999"}});
  const double bar = 0.1 * canvas.scale();
  const double by = top + size + 14;
  svg.leaf("line", {{"x1", svgNumber(left)},
                    {"y1", svgNumber(by)},
                    {"x2", svgNumber(left + bar)},
                    {"y2", svgNumber(by)},
                    {"stroke", "#000"},
                    {"stroke-width", "2"}});
  svg.leaf("text",
           {{"x", svgNumber(left + bar + 6)}, {"y", svgNumber(by + 4)}, {"font-size", "11"}},
           "10 cm   (log-density range " + svgNumber(grid.log_max - grid.log_min) + ")");
}

void drawPanel(SvgWriter& svg, const SampleContext& context, const DensityPanel& panel,
               std::size_t n, const DensityLayout& layout, const DensityPlotOptions& options) {
  const double left = layout.gap + n * (options.panel_px + layout.gap);
  const double top = layout.header + layout.panel_header;
  const PanelCanvas canvas(svg, context, layout, left, top);
  svg.open("g", {{"class", "panel"}, {"data-title", panel.title}});
  drawPanelTitle(svg, panel, left, layout);
  drawClippedView(canvas, context, panel, "clip" + std::to_string(n), left, top, options.panel_px);
  drawPanelFrame(canvas, panel.grid, left, top, options.panel_px);
  svg.close();  // panel
}

/// What the heat ramp means (each panel is scaled to its own maximum).
void drawColourKey(SvgWriter& svg, const DensityLayout& layout) {
  const double gap = layout.gap;
  const double key_y = layout.height - layout.legend;
  svg.leaf("text", {{"x", svgNumber(gap)}, {"y", svgNumber(key_y + 11)}, {"font-size", "11"}},
           "less likely");
  for (int k = 0; k < 8; ++k) {
    svg.leaf("rect", {{"class", "key"},
                      {"x", svgNumber(gap + 62 + 14 * k)},
                      {"y", svgNumber(key_y)},
                      {"width", "14"},
                      {"height", "14"},
                      {"fill", heatColour(k / 7.0)},
                      {"fill-opacity", "0.85"}});
  }
  svg.leaf(
      "text",
      {{"x", svgNumber(gap + 62 + 14 * 8 + 6)}, {"y", svgNumber(key_y + 11)}, {"font-size", "11"}},
      "more likely (each panel scaled to its own maximum)");
}

}  // namespace

DensityGrid evaluateDensity(const LearnableSampler& sampler, const SampleContext& context,
                            int cells, int z_levels) {
  const Bounds& b = context.bounds;
  if (b.dimension() < 2) throw Error("cannot draw a density over fewer than two axes");
  cells = std::max(cells, 2);
  z_levels = b.dimension() >= 3 ? std::max(z_levels, 1) : 1;
  Eigen::MatrixXd log_values(cells, cells);
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < cells; ++j) {
      double best = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < z_levels; ++k) {
        const double w = z_levels == 1 ? 0.5 : (k + 0.5) / z_levels;
        best = std::max(
            best, sampler.logDensity(context, pointAt(b, (i + 0.5) / cells, (j + 0.5) / cells, w)));
      }
      log_values(i, j) = best;
    }
  }
  DensityGrid grid;
  grid.log_max = log_values.maxCoeff();
  grid.log_min = log_values.minCoeff();
  grid.values = (log_values.array() - grid.log_max).exp().matrix();
  // A flat density (theta = 0) has no maximum to speak of: draw it in the middle colour.
  if (grid.log_max - grid.log_min < 1e-9) grid.values.setConstant(0.5);
  return grid;
}

std::string renderDensitySvg(const SampleContext& context, const std::vector<DensityPanel>& panels,
                             const DensityPlotOptions& options) {
  if (context.scene == nullptr) throw Error("cannot draw a density without the scene");
  if (panels.empty()) throw Error("cannot draw a density plot without panels");
  const DensityLayout layout = layoutOf(context, panels.size(), options);
  SvgWriter svg;
  openDocument(svg, context, options, layout);
  for (std::size_t n = 0; n < panels.size(); ++n) {
    drawPanel(svg, context, panels[n], n, layout, options);
  }
  drawColourKey(svg, layout);
  svg.close();
  return svg.str();
}

}  // namespace refinery::app
