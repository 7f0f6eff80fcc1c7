#include "pictures/svg_render.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <set>
#include <string>

#include "pictures/svg_writer.h"
#include "pictures/top_view.h"
#include "refinery/error.h"
#include "refinery/robot_state.h"

namespace refinery {

namespace {

using detail::Footprint;
using detail::SvgAttributes;
using detail::svgNumber;
using detail::SvgWriter;
using Vec2 = Eigen::Vector2d;

// Colours (a colour-blind-friendly palette where it matters: the phases).
constexpr const char* kTableFill = "#efe6d2";
constexpr const char* kTableStroke = "#a89770";
constexpr const char* kTargetFill = "#ffb000";
constexpr const char* kTargetStroke = "#7a4a00";
constexpr const char* kObstructionFill = "#8fb8e0";
constexpr const char* kObstructionStroke = "#2c5d8f";
constexpr const char* kFixedFill = "#333333";
constexpr const char* kFixedStroke = "#000000";
constexpr const char* kRobotStroke = "#444444";
constexpr const char* kGraspColour = "#c2187a";
constexpr const char* kPutdownColour = "#008b8b";
constexpr const char* kBaseColour = "#555555";

struct PhaseStyle {
  const char* phase;
  const char* colour;
};
constexpr PhaseStyle kPhases[] = {
    {"transit", "#1f77b4"}, {"approach", "#ff7f0e"}, {"lift", "#2ca02c"},
    {"place", "#9467bd"},   {"retreat", "#8c564b"},  {"base", "#7f7f7f"},
};
constexpr const char* kOtherPhaseColour = "#e7298a";

const char* phaseColour(const std::string& phase) {
  for (const auto& p : kPhases) {
    if (phase == p.phase) return p.colour;
  }
  return kOtherPhaseColour;
}

// Layout (pixels).
constexpr double kMargin = 16.0;
constexpr double kLineHeight = 18.0;  // of the title band
constexpr double kFooterHeight = 48.0;
constexpr double kLegendWidth = 230.0;
constexpr double kLegendRow = 18.0;
constexpr double kWorldPadding = 0.12;  // metres around everything drawn (room for labels)
constexpr double kLightRegion = 0.35;   // opacity of stash and other regions, times their alpha

// ---- What is drawn, in world coordinates ------------------------------------------------

enum class Role { Table, Target, Obstruction, Fixed };

struct BodyDraw {
  std::string name;
  Role role = Role::Obstruction;
  std::vector<Footprint> outline;
};

struct RegionDraw {
  std::string name;
  std::string role;  // "goal", "stash" or "other"
  Footprint outline;
  Eigen::Vector4d colour;
};

struct RobotPose {
  std::vector<Footprint> outline;
  Vec2 centre = Vec2::Zero();
  Vec2 heading = Vec2::UnitX();
  double reach = 0.3;  // half the footprint's extent along the heading (for the tick)
};

struct PathDraw {
  std::string action;
  std::string phase;
  std::string arm;
  std::vector<Vec2> points;
};

/// A plan step's number, on the middle of its first motion.
struct StepBadge {
  int step = 0;
  std::string action;
  Vec2 at = Vec2::Zero();
};

struct MarkerDraw {
  std::string kind;  // "grasp", "putdown", "base" or "other"
  std::string name;
  std::string value;
  Vec2 at = Vec2::Zero();
  Vec2 toward = Vec2::Zero();
  bool has_toward = false;
};

struct MoveDraw {
  std::string name;
  Role role = Role::Obstruction;
  std::vector<Footprint> outline;
  Vec2 from = Vec2::Zero();
  Vec2 to = Vec2::Zero();
};

struct Extent {
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = Vec2::Constant(-std::numeric_limits<double>::infinity());
  void add(const Vec2& p) {
    if (!p.allFinite()) return;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void add(const Footprint& f) {
    if (f.circle) {
      add(f.centre - Vec2::Constant(f.radius));
      add(f.centre + Vec2::Constant(f.radius));
    }
    for (const auto& p : f.polygon) add(p);
  }
  bool valid() const { return lo.x() <= hi.x() && lo.y() <= hi.y(); }
};

std::vector<Footprint> outlineOf(const std::vector<PlacedShape>& shapes, const Pose& pose) {
  std::vector<Footprint> out;
  for (const auto& s : shapes) {
    Footprint f = detail::footprintOf(s.shape, pose * s.origin);
    if (!f.empty()) out.push_back(std::move(f));
  }
  return out;
}

Role roleOf(const SceneBody& body, const std::vector<std::string>& targets) {
  switch (body.kind) {
    case BodyKind::Table: return Role::Table;
    case BodyKind::Fixed: return Role::Fixed;
    case BodyKind::Movable: break;
  }
  return std::find(targets.begin(), targets.end(), body.name) != targets.end() ? Role::Target
                                                                               : Role::Obstruction;
}

/// The link whose collision boxes are the base's footprint: "base_link", or the first link
/// with geometry below the base group's last joint.
int baseLinkOf(const RobotModel& robot) {
  const int named = robot.linkIndex("base_link");
  if (named >= 0 && !robot.links()[named].collision.empty()) return named;
  if (!robot.hasGroup("base") || robot.group("base").variables.empty()) return -1;
  int link = robot.joints()[robot.variableJoint(robot.group("base").variables.back())].child_link;
  while (link >= 0 && robot.links()[link].collision.empty()) {
    int next = -1;
    for (const int j : robot.links()[link].child_joints) {
      if (robot.joints()[j].type == JointType::Fixed) {
        next = robot.joints()[j].child_link;
        break;
      }
    }
    link = next;
  }
  return link;
}

RobotPose robotPoseOf(const RobotModel& model, int base_link, const RobotState& state) {
  RobotPose r;
  const Pose& pose = state.linkPose(base_link);
  r.outline = outlineOf(model.links()[base_link].collision, pose);
  r.centre = pose.translation().head<2>();
  const Vec2 heading = pose.linear().col(0).head<2>();
  if (heading.norm() > 1e-9) r.heading = heading.normalized();
  double reach = 0.0;
  for (const auto& f : r.outline) {
    if (f.circle) reach = std::max(reach, (f.centre - r.centre).dot(r.heading) + f.radius);
    for (const auto& p : f.polygon) reach = std::max(reach, (p - r.centre).dot(r.heading));
  }
  if (reach > 0.0) r.reach = reach;
  return r;
}

/// The point halfway along a polyline.
Vec2 halfway(const std::vector<Vec2>& points) {
  double total = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) total += (points[i] - points[i - 1]).norm();
  double left = 0.5 * total;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double segment = (points[i] - points[i - 1]).norm();
    if (segment >= left && segment > 0.0)
      return points[i - 1] + (points[i] - points[i - 1]) * (left / segment);
    left -= segment;
  }
  return points.front();
}

std::string valueText(const std::string& name, const Eigen::VectorXd& v) {
  std::string text = name + " = (";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%s%.3f", i == 0 ? "" : ", ", v[i]);
    text += buffer;
  }
  return text + ")";
}

MarkerDraw markerOf(const PlanParameter& p) {
  MarkerDraw m;
  m.name = p.name;
  m.value = valueText(p.name, p.value.values);
  const Eigen::VectorXd& v = p.value.values;
  if (p.role == roles::kBase) {
    m.kind = "base";
    m.at = (p.frame * Eigen::Vector3d(v[0], v[1], 0.0)).head<2>();
    if (p.fixed && v.size() >= 3) {  // where the robot starts: (x, y, theta) in the world
      m.toward = m.at + Vec2(std::cos(v[2]), std::sin(v[2]));
      m.has_toward = true;
    } else if (!p.fixed) {  // the base faces what it approaches (the frame's origin)
      m.toward = p.frame.translation().head<2>();
      m.has_toward = true;
    }
    return m;
  }
  const Eigen::Vector3d local(v[0], v[1], v.size() >= 3 ? v[2] : 0.0);
  m.at = (p.frame * local).head<2>();
  m.toward = p.frame.translation().head<2>();
  m.has_toward = true;
  if (p.role == roles::kGrasp) {
    m.kind = "grasp";
  } else if (p.role == roles::kPlace) {
    m.kind = "putdown";
  } else {
    m.kind = "other";
  }
  return m;
}

/// The robot state at one waypoint of a trajectory.
RobotState stateAt(const Trajectory& t, const JointGroup& group, const Eigen::VectorXd& waypoint) {
  RobotState state = t.start->robot;
  state.setGroupPositions(group, waypoint);
  return state;
}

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

std::string rgbOf(const Eigen::Vector4d& c) {
  auto channel = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
  };
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", channel(c[0]), channel(c[1]),
                channel(c[2]));
  return buffer;
}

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

// ---- Drawing ----------------------------------------------------------------------------

class Painter {
 public:
  Painter(SvgWriter& svg, const SvgView& view) : svg_(svg), view_(view) {}

  std::string point(const Vec2& world) const {
    const Vec2 p = view_.toSvg(world);
    return svgNumber(p.x()) + "," + svgNumber(p.y());
  }

  /// A footprint as <circle> or <polygon>, with style attributes.
  void footprint(const Footprint& f, SvgAttributes style) {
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

  void polyline(const std::vector<Vec2>& points, SvgAttributes attributes) {
    std::string d;
    for (std::size_t i = 0; i < points.size(); ++i) d += (i == 0 ? "M " : " L ") + point(points[i]);
    SvgAttributes a{{"d", d}};
    a.insert(a.end(), attributes.begin(), attributes.end());
    svg_.leaf("path", a);
  }

  void line(const Vec2& from_px, const Vec2& to_px, SvgAttributes style) {
    SvgAttributes a{{"x1", svgNumber(from_px.x())},
                    {"y1", svgNumber(from_px.y())},
                    {"x2", svgNumber(to_px.x())},
                    {"y2", svgNumber(to_px.y())}};
    a.insert(a.end(), style.begin(), style.end());
    svg_.leaf("line", a);
  }

  /// A label with a white halo so that it stays readable over shapes.
  void label(const Vec2& px, const std::string& text, SvgAttributes extra = {}) {
    SvgAttributes a{{"x", svgNumber(px.x())}, {"y", svgNumber(px.y())}, {"class", "label"}};
    a.insert(a.end(), extra.begin(), extra.end());
    svg_.leaf("text", a, text);
  }

  /// Top-centre of a set of footprints, in pixels.
  Vec2 topOf(const std::vector<Footprint>& outline) const {
    Extent e;
    for (const auto& f : outline) e.add(f);
    if (!e.valid()) return Vec2::Zero();
    // Highest on the page is the largest world x; centred across world y.
    return view_.toSvg(Vec2(e.hi.x(), 0.5 * (e.lo.y() + e.hi.y())));
  }

  const SvgView& view() const { return view_; }

 private:
  SvgWriter& svg_;
  const SvgView& view_;
};

SvgAttributes bodyStyle(Role role) {
  switch (role) {
    case Role::Table:
      return {{"fill", kTableFill}, {"stroke", kTableStroke}, {"stroke-width", "1.5"}};
    case Role::Target:
      return {{"fill", kTargetFill}, {"stroke", kTargetStroke}, {"stroke-width", "2"}};
    case Role::Obstruction:
      return {{"fill", kObstructionFill}, {"stroke", kObstructionStroke}, {"stroke-width", "1.5"}};
    case Role::Fixed:
      return {{"fill", kFixedFill}, {"stroke", kFixedStroke}, {"stroke-width", "1"}};
  }
  return {};
}

const char* roleClass(Role role) {
  switch (role) {
    case Role::Table: return "table";
    case Role::Target: return "movable target";
    case Role::Obstruction: return "movable obstruction";
    case Role::Fixed: return "fixed";
  }
  return "";
}

const char* roleStroke(Role role) {
  switch (role) {
    case Role::Target: return kTargetStroke;
    case Role::Obstruction: return kObstructionStroke;
    default: return kFixedStroke;
  }
}

const char* markerColour(const std::string& kind) {
  if (kind == "grasp") return kGraspColour;
  if (kind == "putdown") return kPutdownColour;
  return kBaseColour;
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

std::string phaseArrowId(const std::string& phase) {
  for (const auto& p : kPhases) {
    if (phase == p.phase) return "url(#arrow-phase-" + phase + ")";
  }
  return "url(#arrow-phase-other)";
}

struct LegendEntry {
  std::string swatch;  // "fill", "circle", "line", "dashed", "square", "dot", "outline"
  std::string fill;
  std::string stroke;
  std::string text;
  double fill_opacity = 1.0;
};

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
    const LegendEntry& e = entries[i];
    const double cy = y + kLegendRow * i;
    const double sx = x + 10;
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
    } else {
      SvgAttributes a{{"x1", svgNumber(sx - 10)}, {"y1", svgNumber(cy)}, {"x2", svgNumber(sx + 10)},
                      {"y2", svgNumber(cy)},      {"stroke", e.stroke},  {"stroke-width", "2.5"}};
      if (e.swatch == "dashed") a.emplace_back("stroke-dasharray", "4,3");
      svg.leaf("line", a);
    }
    svg.leaf("text", {{"x", svgNumber(x + 28)}, {"y", svgNumber(cy + 4)}, {"class", "legend"}},
             e.text);
  }
  svg.close();
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::string titleOf(const RunOutcome& outcome) {
  char buffer[256];
  std::snprintf(
      buffer, sizeof buffer,
      "%s  \xc2\xb7  plan of %zu steps  \xc2\xb7  %zu MP calls (%zu over all plans)  "
      "\xc2\xb7  %d task plan%s  \xc2\xb7  %.2f s",
      outcome.status.empty() ? (outcome.solved ? "solved" : "not solved") : outcome.status.c_str(),
      outcome.plan.size(), outcome.final_refinement.mp_calls, outcome.all_refinements.mp_calls,
      outcome.task_plans, outcome.task_plans == 1 ? "" : "s", outcome.wall_time_s);
  return buffer;
}

}  // namespace

SvgRenderOptions svgOptionsFor(const PictureHints& hints) {
  SvgRenderOptions options;
  options.target_objects = hints.goal_objects;
  options.goal_regions = hints.goal_regions;
  options.stash_regions = hints.spare_regions;
  return options;
}

std::string renderRunSvg(const RunOutcome& outcome, const RobotModel& robot,
                         const std::vector<ArmInfo>& arms, const SvgRenderOptions& options) {
  if (outcome.scene == nullptr || outcome.initial_state == nullptr) {
    throw Error("cannot draw the run: it has no scene or initial state");
  }
  const Scene& scene = *outcome.scene;
  const SceneState& initial_scene = outcome.initial_state->scene;
  const bool solved = outcome.solved && outcome.final_state != nullptr;

  const std::vector<std::string>& target = options.target_objects;
  auto isGoal = [&](const std::string& region) {
    return std::find(options.goal_regions.begin(), options.goal_regions.end(), region) !=
           options.goal_regions.end();
  };
  auto isStash = [&](const std::string& region) {
    if (isGoal(region)) return false;
    return options.stash_regions.empty() ||
           std::find(options.stash_regions.begin(), options.stash_regions.end(), region) !=
               options.stash_regions.end();
  };

  // ---- Collect everything in world coordinates.
  Extent extent;
  std::vector<BodyDraw> bodies;
  for (const auto& body : scene.bodies()) {
    BodyDraw b;
    b.name = body.name;
    b.role = roleOf(body, target);
    const Pose pose = body.kind == BodyKind::Movable ? initial_scene.pose(body.name) : body.pose;
    if (body.kind == BodyKind::Table && body.surface) {
      b.outline.push_back(
          detail::rectangleFootprint(pose * body.surface->origin, body.surface->size));
    } else {
      b.outline = outlineOf(body.shapes, pose);
    }
    for (const auto& f : b.outline) extent.add(f);
    bodies.push_back(std::move(b));
  }

  std::vector<RegionDraw> regions;
  for (const auto& region : scene.regions()) {
    RegionDraw r;
    r.name = region.name;
    r.role = isGoal(region.name) ? "goal" : isStash(region.name) ? "stash" : "other";
    r.outline = detail::rectangleFootprint(region.pose, region.size);
    r.colour = region.color;
    extent.add(r.outline);
    regions.push_back(std::move(r));
  }

  const int base_link = baseLinkOf(robot);
  std::vector<RobotPose> base_path_poses;
  std::vector<std::vector<Vec2>> base_paths;
  std::vector<PathDraw> paths;
  std::optional<RobotPose> robot_start;
  std::optional<RobotPose> robot_end;
  if (base_link >= 0) {
    robot_start = robotPoseOf(robot, base_link, outcome.initial_state->robot);
    for (const auto& f : robot_start->outline) extent.add(f);
    if (solved) {
      RobotPose end = robotPoseOf(robot, base_link, outcome.final_state->robot);
      if ((end.centre - robot_start->centre).norm() > 0.01 ||
          end.heading.dot(robot_start->heading) < std::cos(0.02)) {
        for (const auto& f : end.outline) extent.add(f);
        robot_end = std::move(end);
      }
    }
  }

  std::vector<StepBadge> badges;
  auto stepOf = [&](const std::string& action) {
    for (std::size_t i = 0; i < outcome.plan.size(); ++i) {
      if (outcome.plan[i].toString() == action) return static_cast<int>(i) + 1;
    }
    return static_cast<int>(badges.size()) + 1;
  };
  auto badgeAt = [&](const Trajectory& t, const std::vector<Vec2>& points) {
    if (points.empty()) return;
    for (const auto& b : badges) {
      if (b.action == t.action) return;
    }
    badges.push_back({stepOf(t.action), t.action, halfway(points)});
  };
  if (solved) {
    for (const Trajectory& t : outcome.trajectories) {
      if (t.start == nullptr || !robot.hasGroup(t.group) || t.waypoints.empty()) continue;
      const JointGroup& group = robot.group(t.group);
      const ArmInfo* arm = armOfGroup(arms, t.group);
      if (arm != nullptr) {
        const int tip = robot.linkIndex(arm->tip_link);
        if (tip < 0) continue;
        PathDraw path{t.action, t.phase, arm->name, {}};
        for (const auto& w : t.waypoints) {
          path.points.push_back(stateAt(t, group, w).linkPose(tip).translation().head<2>());
          extent.add(path.points.back());
        }
        badgeAt(t, path.points);
        paths.push_back(std::move(path));
      } else if (base_link >= 0) {
        std::vector<Vec2> centres;
        const std::size_t n = t.waypoints.size();
        const std::size_t every = std::max<std::size_t>(1, n / 6);
        for (std::size_t i = 0; i < n; ++i) {
          RobotPose pose = robotPoseOf(robot, base_link, stateAt(t, group, t.waypoints[i]));
          centres.push_back(pose.centre);
          for (const auto& f : pose.outline) extent.add(f);
          if (i % every == 0 && i > 0 && i + 1 < n) base_path_poses.push_back(std::move(pose));
        }
        badgeAt(t, centres);
        base_paths.push_back(std::move(centres));
      }
    }
  }

  std::vector<MarkerDraw> markers;
  for (const auto& p : outcome.parameters) {
    // A fixed value (where the robot starts) is the robot's start footprint already.
    if (p.fixed || !p.assigned || p.value.values.size() < 2) continue;
    markers.push_back(markerOf(p));
    extent.add(markers.back().at);
  }

  std::vector<MoveDraw> moves;
  if (solved) {
    for (const auto& body : scene.bodies()) {
      if (body.kind != BodyKind::Movable) continue;
      const Pose from = initial_scene.pose(body.name);
      const Pose to = outcome.final_state->scene.worldPose(body.name, &outcome.final_state->robot);
      if ((to.translation() - from.translation()).norm() < 0.005) continue;
      MoveDraw m{body.name, roleOf(body, target), outlineOf(body.shapes, to),
                 from.translation().head<2>(), to.translation().head<2>()};
      for (const auto& f : m.outline) extent.add(f);
      moves.push_back(std::move(m));
    }
  }

  if (!extent.valid()) {  // nothing at all: a metre around the origin
    extent.add(Vec2(-0.5, -0.5));
    extent.add(Vec2(0.5, 0.5));
  }
  extent.lo -= Vec2::Constant(kWorldPadding);
  extent.hi += Vec2::Constant(kWorldPadding);

  // ---- The view: world x up, world y to the left.
  const Vec2 size = extent.hi - extent.lo;
  SvgView view;
  view.scale = std::min(options.pixels_per_metre, options.max_drawing_px / size.maxCoeff());
  const double draw_width = size.y() * view.scale;
  const double draw_height = size.x() * view.scale;

  // ---- The legend's entries: only what the picture shows.
  std::vector<LegendEntry> legend;
  auto hasRole = [&](Role role) {
    return std::any_of(bodies.begin(), bodies.end(), [&](const auto& b) { return b.role == role; });
  };
  if (hasRole(Role::Table)) legend.push_back({"fill", kTableFill, kTableStroke, "table (top)"});
  if (hasRole(Role::Target))
    legend.push_back({"circle", kTargetFill, kTargetStroke,
                      std::string(target.size() == 1 ? "target object (" : "target objects (") +
                          joined(target) + ")"});
  if (hasRole(Role::Obstruction))
    legend.push_back({"circle", kObstructionFill, kObstructionStroke, "other movable objects"});
  if (hasRole(Role::Fixed)) legend.push_back({"fill", kFixedFill, kFixedStroke, "fixed obstacles"});
  for (const char* role : {"goal", "stash", "other"}) {
    for (const auto& r : regions) {
      if (r.role != role) continue;
      std::vector<std::string> goals;
      for (const auto& g : regions)
        if (g.role == "goal") goals.push_back(g.name);
      const std::string text =
          std::string(role) == "goal"
              ? std::string(goals.size() == 1 ? "goal region (" : "goal regions (") +
                    joined(goals) + ")"
          : std::string(role) == "stash" ? "stash regions"
                                         : "other regions";
      const double alpha = std::clamp(r.colour[3], 0.0, 1.0);
      legend.push_back({"fill", rgbOf(r.colour), rgbOf(r.colour * 0.6), text,
                        r.role == "goal" ? alpha : kLightRegion * alpha});
      break;
    }
  }
  if (robot_start) legend.push_back({"fill", "#d8d8d8", kRobotStroke, "robot base at start"});
  if (robot_end) legend.push_back({"outline", "none", "#000000", "robot base at end"});
  if (!moves.empty()) legend.push_back({"outline", "none", kTargetStroke, "objects at the end"});
  std::set<std::string> phases_shown;
  for (const auto& p : paths) phases_shown.insert(p.phase);
  if (!base_paths.empty()) phases_shown.insert("base");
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
  auto hasMarker = [&](const char* kind) {
    return std::any_of(markers.begin(), markers.end(),
                       [&](const auto& m) { return m.kind == kind; });
  };
  if (hasMarker("grasp")) legend.push_back({"dot", "#ffffff", kGraspColour, "grasp pose values"});
  if (hasMarker("putdown"))
    legend.push_back({"dot", "#ffffff", kPutdownColour, "putdown pose values"});
  if (hasMarker("base")) legend.push_back({"square", "#ffffff", kBaseColour, "base pose values"});
  if (!badges.empty())
    legend.push_back({"badge", "#222222", "#ffffff", "plan step (on its first motion)"});

  const double legend_height = kLegendRow * legend.size() + 24.0;
  const double width = kMargin + draw_width + kMargin + kLegendWidth;
  // The title band: the title, the subtitle, an unsolved run's message (wrapped).
  const std::size_t chars_per_line =
      std::max<std::size_t>(60, static_cast<std::size_t>((width - 2 * kMargin) / 6.8));
  std::vector<std::string> notes;
  if (!options.subtitle.empty()) notes.push_back(options.subtitle);
  if (!outcome.solved && !outcome.message.empty()) {
    for (auto& line : wrap(outcome.message, chars_per_line, 3)) notes.push_back(std::move(line));
  }
  const double title_height = 24.0 + kLineHeight * notes.size() + 22.0;
  view.origin =
      Vec2(kMargin + view.scale * extent.hi.y(), title_height + view.scale * extent.hi.x());
  const double height = title_height + std::max(draw_height, legend_height) + kFooterHeight;

  // ---- Write.
  SvgWriter svg;
  svg.raw("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  svg.open("svg", {{"xmlns", "http://www.w3.org/2000/svg"},
                   {"width", svgNumber(width)},
                   {"height", svgNumber(height)},
                   {"viewBox", "0 0 " + svgNumber(width) + " " + svgNumber(height)},
                   {"data-scale", svgNumber(view.scale)},
                   {"data-origin-x", svgNumber(view.origin.x())},
                   {"data-origin-y", svgNumber(view.origin.y())},
                   {"data-orientation", "world x up, world y left"}});
  svg.leaf("title", {}, "refinery run: " + titleOf(outcome));
  writeDefs(svg);
  svg.leaf("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "#ffffff"}});
  svg.leaf("rect", {{"x", svgNumber(kMargin)},
                    {"y", svgNumber(title_height)},
                    {"width", svgNumber(draw_width)},
                    {"height", svgNumber(draw_height)},
                    {"fill", "#fafafa"},
                    {"stroke", "#dddddd"}});

  // Title.
  svg.leaf("text", {{"x", svgNumber(kMargin)}, {"y", "24"}, {"class", "title"}}, titleOf(outcome));
  for (std::size_t i = 0; i < notes.size(); ++i) {
    svg.leaf("text",
             {{"x", svgNumber(kMargin)},
              {"y", svgNumber(24.0 + kLineHeight * (i + 1))},
              {"class", i == 0 && !options.subtitle.empty() ? "subtitle" : "subtitle message"}},
             notes[i]);
  }

  Painter paint(svg, view);
  auto labelAbove = [&](const std::vector<Footprint>& outline, const std::string& text,
                        SvgAttributes extra = {}) {
    const Vec2 top = paint.topOf(outline);
    paint.label(top - Vec2(0, 4), text, std::move(extra));
  };

  // Tables, then regions on them, then obstacles and objects.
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
    paint.label(view.toSvg(Vec2(e.hi.x(), e.hi.y())) + Vec2(-2, -3), r.name,
                {{"fill", rgbOf(r.colour * 0.5)}, {"text-anchor", "end"}});
    svg.close();
  }
  svg.close();

  // The robot: start footprint, the base path, the end footprint.
  auto drawRobot = [&](const RobotPose& r, const std::string& cls, SvgAttributes style) {
    svg.open("g", {{"class", "robot " + cls}});
    for (const auto& f : r.outline) paint.footprint(f, style);
    const Vec2 c = view.toSvg(r.centre + r.heading * (0.5 * r.reach));
    const Vec2 tip = view.toSvg(r.centre + r.heading * (r.reach + 0.06));
    paint.line(c, tip, {{"stroke", kRobotStroke}, {"stroke-width", "2"}});
    svg.close();
  };
  if (robot_start) {
    drawRobot(*robot_start, "start",
              {{"fill", "#d8d8d8"},
               {"fill-opacity", "0.6"},
               {"stroke", kRobotStroke},
               {"stroke-width", "1.5"}});
    paint.label(view.toSvg(robot_start->centre - 0.5 * robot_start->reach * robot_start->heading),
                "robot (start)", {{"fill", kRobotStroke}});
  }
  for (const auto& r : base_path_poses) {
    drawRobot(r, "path",
              {{"fill", "none"},
               {"stroke", "#999999"},
               {"stroke-width", "0.8"},
               {"stroke-opacity", "0.7"}});
  }
  for (const auto& path : base_paths) {
    paint.polyline(path, {{"class", "base-path phase-base"},
                          {"fill", "none"},
                          {"stroke", phaseColour("base")},
                          {"stroke-width", "2.5"},
                          {"marker-end", phaseArrowId("base")}});
  }
  if (robot_end) {
    drawRobot(*robot_end, "end",
              {{"fill", "none"},
               {"stroke", "#000000"},
               {"stroke-width", "1.5"},
               {"stroke-dasharray", "6,3"}});
  }

  svg.open("g", {{"class", "objects"}});
  for (const auto& b : bodies) {
    if (b.role == Role::Table) continue;
    svg.open("g", {{"class", std::string("body ") + roleClass(b.role)}, {"data-name", b.name}});
    for (const auto& f : b.outline) paint.footprint(f, bodyStyle(b.role));
    labelAbove(b.outline, b.name,
               b.role == Role::Target ? SvgAttributes{{"font-weight", "bold"}} : SvgAttributes{});
    svg.close();
  }
  svg.close();

  // Where objects ended up: a dashed outline and an arrow from where they started.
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

  // The parameter values' arrows go under the paths (an approach runs along its grasp
  // value's arrow), their dots above.
  svg.open("g", {{"class", "parameter-arrows"}});
  for (const auto& m : markers) {
    if (!m.has_toward) continue;
    const Vec2 at = view.toSvg(m.at);
    const Vec2 d = view.toSvg(m.toward) - at;
    if (d.norm() <= 6.0) continue;
    const double length = std::min(0.6 * d.norm(), m.kind == "base" ? 26.0 : 16.0);
    paint.line(
        at, at + d.normalized() * length,
        {{"stroke", markerColour(m.kind)},
         {"stroke-width", "1.5"},
         {"marker-end", "url(#arrow-" + std::string(m.kind == "other" ? "base" : m.kind) + ")"}});
  }
  svg.close();

  // Tool-frame paths, one per arm trajectory. A vertical motion (a lift, often) has no
  // extent from above: a ring marks where it happens.
  svg.open("g", {{"class", "ee-paths"}});
  for (const auto& p : paths) {
    svg.open("g", {{"class", "ee-path-group"}});
    svg.leaf("title", {}, p.action + " " + p.phase + " (" + p.arm + " arm)");
    double length_px = 0.0;
    for (std::size_t i = 1; i < p.points.size(); ++i)
      length_px += (p.points[i] - p.points[i - 1]).norm() * view.scale;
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
    if (length_px >= 4.0) style.emplace_back("marker-end", phaseArrowId(p.phase));
    paint.polyline(p.points, style);
    if (length_px < 4.0) {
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

  // Parameter values.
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

  // Plan step numbers.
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

  // Legend, scale bar, axes.
  writeLegend(svg, legend, kMargin + draw_width + kMargin + 8, title_height + 14);
  const double bar = niceScaleLength(view.scale);
  const double bar_y = title_height + draw_height + 26;
  svg.open("g", {{"class", "scale-bar"}, {"data-length-m", svgNumber(bar)}});
  const Vec2 b0(kMargin + 4, bar_y);
  const Vec2 b1 = b0 + Vec2(bar * view.scale, 0);
  paint.line(b0, b1, {{"stroke", "#111111"}, {"stroke-width", "3"}});
  paint.line(b0 - Vec2(0, 5), b0 + Vec2(0, 5), {{"stroke", "#111111"}, {"stroke-width", "1.5"}});
  paint.line(b1 - Vec2(0, 5), b1 + Vec2(0, 5), {{"stroke", "#111111"}, {"stroke-width", "1.5"}});
  svg.leaf("text", {{"x", svgNumber(b1.x() + 8)}, {"y", svgNumber(bar_y + 4)}, {"class", "legend"}},
           lengthText(bar));
  svg.close();
  svg.open("g", {{"class", "axes"}});
  const Vec2 a0(kMargin + draw_width - 30, bar_y + 10);
  paint.line(a0, a0 - Vec2(0, 28),
             {{"stroke", "#111111"}, {"stroke-width", "1.5"}, {"marker-end", "url(#arrow-move)"}});
  paint.line(a0, a0 - Vec2(28, 0),
             {{"stroke", "#111111"}, {"stroke-width", "1.5"}, {"marker-end", "url(#arrow-move)"}});
  svg.leaf("text",
           {{"x", svgNumber(a0.x() + 5)}, {"y", svgNumber(a0.y() - 20)}, {"class", "legend"}}, "x");
  svg.leaf("text",
           {{"x", svgNumber(a0.x() - 38)}, {"y", svgNumber(a0.y() + 4)}, {"class", "legend"}}, "y");
  svg.close();

  svg.close();
  return svg.str();
}

}  // namespace refinery
