#pragma once
/// @file
/// Pictures of a learned sampler's density q(x) ∝ exp(θᵀf(x)) over its parameter's bounds,
/// seen from above with the tables, the target object and the obstructions (the paper's
/// Figures 2 and 3); `refinery plot-sampler` writes them. Same orientation as the run
/// picture (svg_render.h): world x up the page, world y to the left.
///
/// Every panel is a `<g class="panel" data-title="...">` holding one `<rect class="cell">`
/// per grid cell, so that tests and scripts can find them.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "refinery/parameter_sampler.h"

namespace refinery::app {

/// exp(logDensity) on a grid over the horizontal axes (the bounds' first two), the maximum
/// over the third axis where there is one (other axes: their midpoint).
struct DensityGrid {
  Eigen::MatrixXd values;  ///< (cells along axis 0) x (cells along axis 1), max-normalised
  double log_max = 0.0;    ///< the largest log density on the grid
  double log_min = 0.0;
};

/// Evaluates `sampler` in `context` on `cells` x `cells` points (centres of the cells) and
/// `z_levels` levels of the third axis.
DensityGrid evaluateDensity(const LearnableSampler& sampler, const SampleContext& context,
                            int cells = 40, int z_levels = 7);

struct DensityPanel {
  std::string title;  ///< e.g. "after 20 problems"
  std::string note;   ///< a second line, e.g. "mean episode reward 24.5"
  DensityGrid grid;
};

struct DensityPlotOptions {
  std::string title;     ///< the document's title line
  std::string subtitle;  ///< a second line (config, seed)
  double panel_px = 320.0;
  double margin_m = 0.12;  ///< scene shown around the bounds
};

/// The SVG document: one panel per entry, side by side, all in `context` (its scene and
/// state, bounds and frame). Throws Error when `context` has no scene or `panels` is empty.
std::string renderDensitySvg(const SampleContext& context, const std::vector<DensityPanel>& panels,
                             const DensityPlotOptions& options = {});

}  // namespace refinery::app
