#include "pictures/svg_legend.h"

#include <algorithm>
#include <set>

#include "pictures/svg_layout.h"
#include "pictures/svg_style.h"

namespace refinery::app::detail::run_svg {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

void addBodyEntries(const RunScene& scene, const std::vector<std::string>& targets,
                    std::vector<LegendEntry>& legend) {
  auto hasRole = [&](Role role) {
    return std::any_of(scene.bodies.begin(), scene.bodies.end(),
                       [&](const auto& b) { return b.role == role; });
  };
  if (hasRole(Role::Table)) legend.push_back({"fill", kTableFill, kTableStroke, "table (top)"});
  if (hasRole(Role::Target))
    legend.push_back({"circle", kTargetFill, kTargetStroke,
                      std::string(targets.size() == 1 ? "target object (" : "target objects (") +
                          joined(targets) + ")"});
  if (hasRole(Role::Obstruction))
    legend.push_back({"circle", kObstructionFill, kObstructionStroke, "other movable objects"});
  if (hasRole(Role::Fixed)) legend.push_back({"fill", kFixedFill, kFixedStroke, "fixed obstacles"});
}

/// One entry per region role present, in the colour (and opacity) of its first region.
void addRegionEntries(const std::vector<RegionDraw>& regions, std::vector<LegendEntry>& legend) {
  std::vector<std::string> goals;
  for (const auto& g : regions)
    if (g.role == "goal") goals.push_back(g.name);
  for (const char* role : {"goal", "stash", "other"}) {
    const auto first =
        std::find_if(regions.begin(), regions.end(), [&](const auto& r) { return r.role == role; });
    if (first == regions.end()) continue;
    const RegionDraw& r = *first;
    const std::string text =
        std::string(role) == "goal"
            ? std::string(goals.size() == 1 ? "goal region (" : "goal regions (") + joined(goals) +
                  ")"
        : std::string(role) == "stash" ? "stash regions"
                                       : "other regions";
    const double alpha = std::clamp(r.colour[3], 0.0, 1.0);
    legend.push_back({"fill", rgbOf(r.colour), rgbOf(r.colour * 0.6), text,
                      r.role == "goal" ? alpha : kLightRegion * alpha});
  }
}

void addRobotEntries(const RunScene& scene, std::vector<LegendEntry>& legend) {
  if (scene.robot_start) legend.push_back({"fill", "#d8d8d8", kRobotStroke, "robot base at start"});
  if (scene.robot_end) legend.push_back({"outline", "none", "#000000", "robot base at end"});
  if (!scene.moves.empty())
    legend.push_back({"outline", "none", kTargetStroke, "objects at the end"});
}

/// The phases drawn, the known ones in kPhases' order, then the others by name.
void addPhaseEntries(const RunScene& scene, std::vector<LegendEntry>& legend) {
  std::set<std::string> phases_shown;
  for (const auto& p : scene.paths) phases_shown.insert(p.phase);
  if (!scene.base_paths.empty()) phases_shown.insert("base");
  for (const auto& p : kPhases) {
    if (phases_shown.count(p.phase) != 0) {
      legend.push_back({std::string(p.phase) == "retreat" ? "dashed" : "line", "none", p.colour,
                        std::string(p.phase) == "base" ? "base path (centre)"
                                                       : std::string(p.phase) + " (tool frame)"});
    }
  }
  for (const auto& phase : phases_shown) {
    if (std::string(phaseColour(phase)) == kOtherPhaseColour)
      legend.push_back({"line", "none", kOtherPhaseColour, phase + " (tool frame)"});
  }
}

void addMarkerEntries(const RunScene& scene, std::vector<LegendEntry>& legend) {
  auto hasMarker = [&](const char* kind) {
    return std::any_of(scene.markers.begin(), scene.markers.end(),
                       [&](const auto& m) { return m.kind == kind; });
  };
  if (hasMarker("grasp")) legend.push_back({"dot", "#ffffff", kGraspColour, "grasp pose values"});
  if (hasMarker("putdown"))
    legend.push_back({"dot", "#ffffff", kPutdownColour, "putdown pose values"});
  if (hasMarker("base")) legend.push_back({"square", "#ffffff", kBaseColour, "base pose values"});
  if (!scene.badges.empty())
    legend.push_back({"badge", "#222222", "#ffffff", "plan step (on its first motion)"});
}

/// The swatch of one entry, centred at (sx, cy).
void writeSwatch(SvgWriter& svg, const LegendEntry& e, double sx, double cy) {
  if (e.swatch == "fill" || e.swatch == "outline") {
    SvgAttributes a{{"x", svgNumber(sx - 8)}, {"y", svgNumber(cy - 6)}, {"width", "16"},
                    {"height", "12"},         {"fill", e.fill},         {"stroke", e.stroke}};
    if (e.swatch == "outline") a.emplace_back("stroke-dasharray", "3,2");
    if (e.fill_opacity < 1.0) a.emplace_back("fill-opacity", svgNumber(e.fill_opacity));
    svg.leaf("rect", a);
  } else if (e.swatch == "circle" || e.swatch == "dot") {
    svg.leaf("circle", {{"cx", svgNumber(sx)},
                        {"cy", svgNumber(cy)},
                        {"r", e.swatch == "dot" ? "4" : "6"},
                        {"fill", e.fill},
                        {"stroke", e.stroke},
                        {"stroke-width", "1.5"}});
  } else if (e.swatch == "badge") {
    svg.leaf("circle",
             {{"cx", svgNumber(sx)}, {"cy", svgNumber(cy)}, {"r", "7"}, {"fill", e.fill}});
    svg.leaf("text", {{"x", svgNumber(sx)}, {"y", svgNumber(cy + 3.5)}, {"class", "badge"}}, "1");
  } else if (e.swatch == "square") {
    svg.leaf("rect", {{"x", svgNumber(sx - 4)},
                      {"y", svgNumber(cy - 4)},
                      {"width", "8"},
                      {"height", "8"},
                      {"fill", e.fill},
                      {"stroke", e.stroke},
                      {"stroke-width", "1.5"}});
  } else {  // "line" or "dashed"
    SvgAttributes a{{"x1", svgNumber(sx - 10)}, {"y1", svgNumber(cy)}, {"x2", svgNumber(sx + 10)},
                    {"y2", svgNumber(cy)},      {"stroke", e.stroke},  {"stroke-width", "2.5"}};
    if (e.swatch == "dashed") a.emplace_back("stroke-dasharray", "4,3");
    svg.leaf("line", a);
  }
}

}  // namespace

std::vector<LegendEntry> legendEntries(const RunScene& scene, const SvgRenderOptions& options) {
  std::vector<LegendEntry> legend;
  addBodyEntries(scene, options.target_objects, legend);
  addRegionEntries(scene.regions, legend);
  addRobotEntries(scene, legend);
  addPhaseEntries(scene, legend);
  addMarkerEntries(scene, legend);
  return legend;
}

void writeLegend(SvgWriter& svg, const std::vector<LegendEntry>& entries, double x, double y) {
  svg.open("g", {{"class", "legend-box"}});
  svg.leaf("rect", {{"x", svgNumber(x - 8)},
                    {"y", svgNumber(y - 14)},
                    {"width", svgNumber(kLegendWidth - 16)},
                    {"height", svgNumber(kLegendRow * entries.size() + 10)},
                    {"fill", "#ffffff"},
                    {"stroke", "#bbbbbb"},
                    {"rx", "4"}});
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double cy = y + kLegendRow * i;
    writeSwatch(svg, entries[i], x + 10, cy);
    svg.leaf("text", {{"x", svgNumber(x + 28)}, {"y", svgNumber(cy + 4)}, {"class", "legend"}},
             entries[i].text);
  }
  svg.close();
}

}  // namespace refinery::app::detail::run_svg
