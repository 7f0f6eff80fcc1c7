#pragma once
/// @file
/// Everything the browser replay shows, as one JSON document: the scene, the robot's
/// drawing, the frames of the final trajectories, the plan steps, the sampled and the
/// rejected parameter values, and the learned densities. replay_page.h wraps it in the page.
///
/// Keys: title, subtitle, solved, status, message, plan (operators), goal {objects,
/// regions}, scene {bodies [{name, kind, role, pose, shapes}], regions [{name, kind, pose,
/// size, color}]}, robot {name, links [{name, visual, shapes}]}, meshes [{positions,
/// indices, source}] (shapes of type "mesh" refer to them by index), frames {count, times,
/// objects, link_poses, object_poses} (base64 float32; poses [x y z qx qy qz qw] per frame,
/// per link of robot.links or object of frames.objects), steps [{action, start, end}],
/// samples {final, rejected [{name, type, role, position, reason, plan}]}, densities
/// (replay_density.h).

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pictures/picture_hints.h"
#include "pictures/replay/sample_recorder.h"
#include "refinery/domain.h"
#include "refinery/pipeline.h"
#include "refinery/robot_model.h"
#include "refinery/time_parameterization.h"

namespace refinery::app {

struct ReplayInput {
  const RunOutcome* outcome = nullptr;
  const RobotModel* robot = nullptr;
  std::filesystem::path urdf;  ///< for the visual geometry
  MotionLimits limits;         ///< robotTimingLimits of the run, which timed its trajectories
  PictureHints hints;          ///< goal objects, goal regions, spare regions
  std::string title;
  std::string subtitle;
  const SampleRecorder* recorder = nullptr;            ///< null: no rejected samples shown
  nlohmann::json densities = nlohmann::json::array();  ///< learnedDensities()
  double frame_dt = 0.05;                              ///< seconds between frames
};

/// Throws Error when the outcome has no scene or initial state (a run that did not get as
/// far as its problem), ModelError for a visual mesh that cannot be read.
nlohmann::json replayJson(const ReplayInput& input);

}  // namespace refinery::app
