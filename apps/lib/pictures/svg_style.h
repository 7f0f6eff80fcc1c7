#pragma once
// The run picture's colours and the lookups that pick them: by body role, by trajectory
// phase, by parameter kind. One place, so that a layer and its legend entry cannot drift
// apart.
//
// Private to the pictures/svg_*.cpp files that make renderRunSvg (svg_render.h).

#include <string>

#include <Eigen/Core>

#include "pictures/svg_scene.h"
#include "pictures/svg_writer.h"

namespace refinery::app::detail::run_svg {

// Colours (a colour-blind-friendly palette where it matters: the phases).
inline constexpr const char* kTableFill = "#efe6d2";
inline constexpr const char* kTableStroke = "#a89770";
inline constexpr const char* kTargetFill = "#ffb000";
inline constexpr const char* kTargetStroke = "#7a4a00";
inline constexpr const char* kObstructionFill = "#8fb8e0";
inline constexpr const char* kObstructionStroke = "#2c5d8f";
inline constexpr const char* kFixedFill = "#333333";
inline constexpr const char* kFixedStroke = "#000000";
inline constexpr const char* kRobotStroke = "#444444";
inline constexpr const char* kGraspColour = "#c2187a";
inline constexpr const char* kPutdownColour = "#008b8b";
inline constexpr const char* kBaseColour = "#555555";

/// Opacity of stash and other regions, times their own alpha (goal regions: their alpha).
inline constexpr double kLightRegion = 0.35;

struct PhaseStyle {
  const char* phase;
  const char* colour;
};
/// The phases the picture knows, in the legend's order; any other phase is drawn in
/// kOtherPhaseColour.
inline constexpr PhaseStyle kPhases[] = {
    {"transit", "#1f77b4"}, {"approach", "#ff7f0e"}, {"lift", "#2ca02c"},
    {"place", "#9467bd"},   {"retreat", "#8c564b"},  {"base", "#7f7f7f"},
    {"tuck", "#17becf"},    {"carry", "#bcbd22"},    {"untuck", "#aec7e8"},
};
inline constexpr const char* kOtherPhaseColour = "#e7298a";

const char* phaseColour(const std::string& phase);
/// The `marker-end` value of a path of `phase`: its colour's arrowhead (see writeDefs).
std::string phaseArrowId(const std::string& phase);

/// "#rrggbb" of an RGBA colour in [0, 1] (alpha ignored).
std::string rgbOf(const Eigen::Vector4d& c);

/// Fill and stroke of a body where it starts.
SvgAttributes bodyStyle(Role role);
/// The body's `class` after "body ".
const char* roleClass(Role role);
/// The outline colour of a body where it ends.
const char* roleStroke(Role role);

/// The colour of a parameter marker of `kind` ("grasp", "putdown", otherwise the base's).
const char* markerColour(const std::string& kind);

}  // namespace refinery::app::detail::run_svg
