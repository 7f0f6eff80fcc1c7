#include "pictures/svg_style.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace refinery::app::detail::run_svg {

const char* phaseColour(const std::string& phase) {
  for (const auto& p : kPhases) {
    if (phase == p.phase) return p.colour;
  }
  return kOtherPhaseColour;
}

std::string phaseArrowId(const std::string& phase) {
  for (const auto& p : kPhases) {
    if (phase == p.phase) return "url(#arrow-phase-" + phase + ")";
  }
  return "url(#arrow-phase-other)";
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

}  // namespace refinery::app::detail::run_svg
