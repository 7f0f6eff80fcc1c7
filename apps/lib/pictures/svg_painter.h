#pragma once
// Drawing world shapes on the run picture: footprints, polylines and labels placed through
// an SvgView, written to an SvgWriter.
//
// Private to the pictures/svg_*.cpp files that make renderRunSvg (svg_render.h).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "pictures/svg_render.h"
#include "pictures/svg_writer.h"
#include "pictures/top_view.h"

namespace refinery::app::detail::run_svg {

class Painter {
 public:
  /// Both must outlive the painter.
  Painter(SvgWriter& svg, const SvgView& view) : svg_(svg), view_(view) {}

  /// "x,y" in pixels of a world point.
  std::string point(const Eigen::Vector2d& world) const;

  /// A footprint as <circle> or <polygon>, with style attributes.
  void footprint(const Footprint& f, SvgAttributes style);

  /// A world polyline as a <path>, with its attributes after its `d`.
  void polyline(const std::vector<Eigen::Vector2d>& points, SvgAttributes attributes);

  /// A <line> between two points in pixels.
  void line(const Eigen::Vector2d& from_px, const Eigen::Vector2d& to_px, SvgAttributes style);

  /// A label (centred at `px`, in pixels) with a white halo so that it stays readable
  /// over shapes.
  void label(const Eigen::Vector2d& px, const std::string& text, SvgAttributes extra = {});

  /// Top-centre of a set of footprints, in pixels.
  Eigen::Vector2d topOf(const std::vector<Footprint>& outline) const;

  const SvgView& view() const { return view_; }

 private:
  SvgWriter& svg_;
  const SvgView& view_;
};

}  // namespace refinery::app::detail::run_svg
