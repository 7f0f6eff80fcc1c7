#include "pictures/svg_painter.h"

#include "pictures/svg_scene.h"

namespace refinery::app::detail::run_svg {

using Vec2 = Eigen::Vector2d;

std::string Painter::point(const Vec2& world) const {
  const Vec2 p = view_.toSvg(world);
  return svgNumber(p.x()) + "," + svgNumber(p.y());
}

void Painter::footprint(const Footprint& f, SvgAttributes style) {
  if (f.circle) {
    const Vec2 c = view_.toSvg(f.centre);
    SvgAttributes a{{"cx", svgNumber(c.x())},
                    {"cy", svgNumber(c.y())},
                    {"r", svgNumber(f.radius * view_.scale)}};
    a.insert(a.end(), style.begin(), style.end());
    svg_.leaf("circle", a);
    return;
  }
  std::string points;
  for (const auto& p : f.polygon) points += (points.empty() ? "" : " ") + point(p);
  SvgAttributes a{{"points", points}};
  a.insert(a.end(), style.begin(), style.end());
  svg_.leaf("polygon", a);
}

void Painter::polyline(const std::vector<Vec2>& points, SvgAttributes attributes) {
  std::string d;
  for (std::size_t i = 0; i < points.size(); ++i) d += (i == 0 ? "M " : " L ") + point(points[i]);
  SvgAttributes a{{"d", d}};
  a.insert(a.end(), attributes.begin(), attributes.end());
  svg_.leaf("path", a);
}

void Painter::line(const Vec2& from_px, const Vec2& to_px, SvgAttributes style) {
  SvgAttributes a{{"x1", svgNumber(from_px.x())},
                  {"y1", svgNumber(from_px.y())},
                  {"x2", svgNumber(to_px.x())},
                  {"y2", svgNumber(to_px.y())}};
  a.insert(a.end(), style.begin(), style.end());
  svg_.leaf("line", a);
}

void Painter::label(const Vec2& px, const std::string& text, SvgAttributes extra) {
  SvgAttributes a{{"x", svgNumber(px.x())}, {"y", svgNumber(px.y())}, {"class", "label"}};
  a.insert(a.end(), extra.begin(), extra.end());
  svg_.leaf("text", a, text);
}

Vec2 Painter::topOf(const std::vector<Footprint>& outline) const {
  Extent e;
  e.add(outline);
  if (!e.valid()) return Vec2::Zero();
  // Highest on the page is the largest world x; centred across world y.
  return view_.toSvg(Vec2(e.hi.x(), 0.5 * (e.lo.y() + e.hi.y())));
}

}  // namespace refinery::app::detail::run_svg
