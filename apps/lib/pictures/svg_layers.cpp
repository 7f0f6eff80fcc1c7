#include "pictures/svg_layers.h"

#include <algorithm>
#include <string>
#include <utility>

#include "pictures/svg_style.h"

namespace refinery::app::detail::run_svg {

namespace {

using Vec2 = Eigen::Vector2d;

void drawTables(SvgWriter& svg, Painter& paint, const std::vector<BodyDraw>& bodies) {
  svg.open("g", {{"class", "tables"}});
  for (const auto& b : bodies) {
    if (b.role != Role::Table) continue;
    svg.open("g", {{"class", std::string("body ") + roleClass(b.role)}, {"data-name", b.name}});
    for (const auto& f : b.outline) paint.footprint(f, bodyStyle(b.role));
    // Tables are large: the label goes just inside the top edge.
    paint.label(paint.topOf(b.outline) + Vec2(0, 14), b.name, {{"fill", "#6b5d3a"}});
    svg.close();
  }
  svg.close();
}

/// Goal regions in full colour, the others lighter and dashed.
void drawRegions(SvgWriter& svg, Painter& paint, const std::vector<RegionDraw>& regions) {
  svg.open("g", {{"class", "regions"}});
  for (const auto& r : regions) {
    const double alpha = std::clamp(r.colour[3], 0.0, 1.0);
    SvgAttributes style{
        {"fill", rgbOf(r.colour)}, {"stroke", rgbOf(r.colour * 0.6)}, {"stroke-width", "1.5"}};
    if (r.role == "goal") {
      style.emplace_back("fill-opacity", svgNumber(alpha));
    } else {
      style.emplace_back("fill-opacity", svgNumber(kLightRegion * alpha));
      style.emplace_back("stroke-dasharray", "4,3");
    }
    svg.open("g", {{"class", "region " + r.role}, {"data-name", r.name}});
    paint.footprint(r.outline, style);
    // Outside the upper left corner, so that objects set down on it, the putdown values in
    // front of it and things beside it (the posts of scenario 4) do not hide the name.
    Extent e;
    e.add(r.outline);
    paint.label(paint.view().toSvg(Vec2(e.hi.x(), e.hi.y())) + Vec2(-2, -3), r.name,
                {{"fill", rgbOf(r.colour * 0.5)}, {"text-anchor", "end"}});
    svg.close();
  }
  svg.close();
}

/// One base footprint with a tick along its heading.
void drawRobotPose(SvgWriter& svg, Painter& paint, const RobotPose& r, const std::string& cls,
                   SvgAttributes style) {
  const SvgView& view = paint.view();
  svg.open("g", {{"class", "robot " + cls}});
  for (const auto& f : r.outline) paint.footprint(f, style);
  const Vec2 c = view.toSvg(r.centre + r.heading * (0.5 * r.reach));
  const Vec2 tip = view.toSvg(r.centre + r.heading * (r.reach + 0.06));
  paint.line(c, tip, {{"stroke", kRobotStroke}, {"stroke-width", "2"}});
  svg.close();
}

/// The robot: the start footprint, footprints along the base paths, the base paths, the
/// end footprint (not in a layer group of their own).
void drawRobot(SvgWriter& svg, Painter& paint, const RunScene& scene) {
  if (scene.robot_start) {
    const RobotPose& start = *scene.robot_start;
    drawRobotPose(svg, paint, start, "start",
                  {{"fill", "#d8d8d8"},
                   {"fill-opacity", "0.6"},
                   {"stroke", kRobotStroke},
                   {"stroke-width", "1.5"}});
    paint.label(paint.view().toSvg(start.centre - 0.5 * start.reach * start.heading),
                "robot (start)", {{"fill", kRobotStroke}});
  }
  for (const auto& r : scene.base_path_poses) {
    drawRobotPose(svg, paint, r, "path",
                  {{"fill", "none"},
                   {"stroke", "#999999"},
                   {"stroke-width", "0.8"},
                   {"stroke-opacity", "0.7"}});
  }
  for (const auto& path : scene.base_paths) {
    paint.polyline(path, {{"class", "base-path phase-base"},
                          {"fill", "none"},
                          {"stroke", phaseColour("base")},
                          {"stroke-width", "2.5"},
                          {"marker-end", phaseArrowId("base")}});
  }
  if (scene.robot_end) {
    drawRobotPose(svg, paint, *scene.robot_end, "end",
                  {{"fill", "none"},
                   {"stroke", "#000000"},
                   {"stroke-width", "1.5"},
                   {"stroke-dasharray", "6,3"}});
  }
}

/// Movable objects and fixed obstacles where they start, labelled above.
void drawObjects(SvgWriter& svg, Painter& paint, const std::vector<BodyDraw>& bodies) {
  svg.open("g", {{"class", "objects"}});
  for (const auto& b : bodies) {
    if (b.role == Role::Table) continue;
    svg.open("g", {{"class", std::string("body ") + roleClass(b.role)}, {"data-name", b.name}});
    for (const auto& f : b.outline) paint.footprint(f, bodyStyle(b.role));
    const SvgAttributes extra =
        b.role == Role::Target ? SvgAttributes{{"font-weight", "bold"}} : SvgAttributes{};
    paint.label(paint.topOf(b.outline) - Vec2(0, 4), b.name, extra);
    svg.close();
  }
  svg.close();
}

/// Where objects ended up: a dashed outline and an arrow from where they started.
void drawFinalObjects(SvgWriter& svg, Painter& paint, const std::vector<MoveDraw>& moves) {
  const SvgView& view = paint.view();
  svg.open("g", {{"class", "final-objects"}});
  for (const auto& m : moves) {
    svg.open("g", {{"class", "final-object"}, {"data-name", m.name}});
    // No label: it would crowd the goal region's; the arrow says which object it is.
    svg.leaf("title", {}, m.name + " at the end");
    paint.line(view.toSvg(m.from), view.toSvg(m.to),
               {{"stroke", "#555555"},
                {"stroke-width", "1"},
                {"stroke-dasharray", "3,3"},
                {"marker-end", "url(#arrow-move)"}});
    for (const auto& f : m.outline) {
      paint.footprint(f, {{"fill", m.role == Role::Target ? kTargetFill : kObstructionFill},
                          {"fill-opacity", "0.25"},
                          {"stroke", roleStroke(m.role)},
                          {"stroke-width", "2"},
                          {"stroke-dasharray", "4,2"}});
    }
    svg.close();
  }
  svg.close();
}

/// The parameter values' arrows go under the paths (an approach runs along its grasp
/// value's arrow), their dots above (drawParameters).
void drawParameterArrows(SvgWriter& svg, Painter& paint, const std::vector<MarkerDraw>& markers) {
  const SvgView& view = paint.view();
  svg.open("g", {{"class", "parameter-arrows"}});
  for (const auto& m : markers) {
    if (!m.has_toward) continue;
    const Vec2 at = view.toSvg(m.at);
    const Vec2 d = view.toSvg(m.toward) - at;
    if (d.norm() <= 6.0) continue;  // too short to show a direction
    const double length = std::min(0.6 * d.norm(), m.kind == "base" ? 26.0 : 16.0);
    paint.line(
        at, at + d.normalized() * length,
        {{"stroke", markerColour(m.kind)},
         {"stroke-width", "1.5"},
         {"marker-end", "url(#arrow-" + std::string(m.kind == "other" ? "base" : m.kind) + ")"}});
  }
  svg.close();
}

/// Tool-frame paths, one per arm trajectory. A vertical motion (a lift, often) has no
/// extent from above: a ring marks where it happens.
void drawToolPaths(SvgWriter& svg, Painter& paint, const std::vector<PathDraw>& paths) {
  const SvgView& view = paint.view();
  svg.open("g", {{"class", "ee-paths"}});
  for (const auto& p : paths) {
    svg.open("g", {{"class", "ee-path-group"}});
    svg.leaf("title", {}, p.action + " " + p.phase + " (" + p.arm + " arm)");
    double length_px = 0.0;
    for (std::size_t i = 1; i < p.points.size(); ++i)
      length_px += (p.points[i] - p.points[i - 1]).norm() * view.scale;
    const bool vertical = length_px < 4.0;
    SvgAttributes style{{"class", "ee-path phase-" + p.phase},
                        {"data-phase", p.phase},
                        {"data-arm", p.arm},
                        {"data-action", p.action},
                        {"fill", "none"},
                        {"stroke", phaseColour(p.phase)},
                        {"stroke-width", p.phase == "transit" ? "2.5" : "2"},
                        {"stroke-linejoin", "round"},
                        {"stroke-linecap", "round"}};
    if (p.phase == "retreat") style.emplace_back("stroke-dasharray", "5,4");
    if (!vertical) style.emplace_back("marker-end", phaseArrowId(p.phase));
    paint.polyline(p.points, style);
    if (vertical) {
      const Vec2 c = view.toSvg(p.points.front());
      svg.leaf("circle", {{"class", "ee-path-vertical"},
                          {"cx", svgNumber(c.x())},
                          {"cy", svgNumber(c.y())},
                          {"r", "7"},
                          {"fill", "none"},
                          {"stroke", phaseColour(p.phase)},
                          {"stroke-width", "2"}});
    }
    svg.close();
  }
  svg.close();
}

/// The parameter values: a square for a base pose, a dot otherwise; the value as tooltip.
void drawParameters(SvgWriter& svg, const SvgView& view, const std::vector<MarkerDraw>& markers) {
  svg.open("g", {{"class", "parameters"}});
  for (const auto& m : markers) {
    const char* colour = markerColour(m.kind);
    svg.open("g", {{"class", "parameter " + m.kind}, {"data-name", m.name}});
    svg.leaf("title", {}, m.value);
    const Vec2 at = view.toSvg(m.at);
    if (m.kind == "base") {
      svg.leaf("rect", {{"x", svgNumber(at.x() - 4.5)},
                        {"y", svgNumber(at.y() - 4.5)},
                        {"width", "9"},
                        {"height", "9"},
                        {"fill", "#ffffff"},
                        {"stroke", colour},
                        {"stroke-width", "2"}});
    } else {
      svg.leaf("circle", {{"cx", svgNumber(at.x())},
                          {"cy", svgNumber(at.y())},
                          {"r", "3.5"},
                          {"fill", "#ffffff"},
                          {"stroke", colour},
                          {"stroke-width", "2"}});
    }
    svg.close();
  }
  svg.close();
}

/// Plan step numbers, on top of everything.
void drawStepBadges(SvgWriter& svg, const SvgView& view, const std::vector<StepBadge>& badges) {
  svg.open("g", {{"class", "steps"}});
  for (const auto& b : badges) {
    const Vec2 c = view.toSvg(b.at);
    svg.open("g", {{"class", "step"}, {"data-step", std::to_string(b.step)}});
    svg.leaf("title", {}, std::to_string(b.step) + ". " + b.action);
    svg.leaf("circle", {{"cx", svgNumber(c.x())},
                        {"cy", svgNumber(c.y())},
                        {"r", "7"},
                        {"fill", "#222222"},
                        {"stroke", "#ffffff"},
                        {"stroke-width", "1.5"}});
    svg.leaf("text", {{"x", svgNumber(c.x())}, {"y", svgNumber(c.y() + 3.5)}, {"class", "badge"}},
             std::to_string(b.step));
    svg.close();
  }
  svg.close();
}

}  // namespace

void drawLayers(SvgWriter& svg, Painter& paint, const RunScene& scene) {
  // Tables, then regions on them, then the robot, obstacles and objects.
  drawTables(svg, paint, scene.bodies);
  drawRegions(svg, paint, scene.regions);
  drawRobot(svg, paint, scene);
  drawObjects(svg, paint, scene.bodies);
  drawFinalObjects(svg, paint, scene.moves);
  drawParameterArrows(svg, paint, scene.markers);
  drawToolPaths(svg, paint, scene.paths);
  drawParameters(svg, paint.view(), scene.markers);
  drawStepBadges(svg, paint.view(), scene.badges);
}

}  // namespace refinery::app::detail::run_svg
