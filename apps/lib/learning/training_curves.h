#pragma once
/// @file
/// Training curves: per episode, R(ξ), the motion-planner calls and whether a valid
/// refinement was reached, as moving averages over a window of episodes; drawn as SVG by
/// `refinery train --plot` (one training) and by `refinery bench` (training.svg: each
/// trained system's mean curve per scenario).

#include <string>
#include <vector>

#include "refinery/learning/trainer.h"

namespace refinery::app {

/// The three curves of one training (or of a mean over trainings).
struct TrainingCurves {
  std::vector<double> reward;      ///< R(ξ), moving average
  std::vector<double> mp_calls;    ///< motion-planner calls per episode, moving average
  std::vector<double> solve_rate;  ///< share of episodes with a valid refinement, moving
};

/// The moving window of the curves, in episodes.
constexpr int kCurveWindow = 10;

/// The curves of `episodes`, each point the mean of the last kCurveWindow episodes up to it.
TrainingCurves trainingCurves(const std::vector<EpisodeRecord>& episodes);

/// The mean of several trainings' curves, episode by episode, over the trainings that have
/// that episode.
TrainingCurves meanCurves(const std::vector<TrainingCurves>& curves);

/// One row of panels per group (e.g. a scenario), three panels a row (reward, MP calls,
/// solve rate), one line per entry of the group. `rows[i]` names the row; `lines[i][k]`
/// are its lines.
std::string trainingCurvesSvg(
    const std::string& title, const std::vector<std::string>& rows,
    const std::vector<std::vector<std::pair<std::string, TrainingCurves>>>& lines);

}  // namespace refinery::app
