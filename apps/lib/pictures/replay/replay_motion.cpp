#include "pictures/replay/replay_motion.h"

#include <cmath>

#include "pictures/replay/replay_geometry.h"
#include "refinery/trajectory_timing.h"

namespace refinery::app::detail::replay {

namespace {

void appendPose(std::vector<float>& out, const Pose& pose) {
  for (const double v : poseArray(pose)) out.push_back(static_cast<float>(v));
}

void addFrame(ReplayFrames& frames, double time, const RobotState& robot, const SceneState& scene,
              const std::vector<int>& links) {
  frames.times.push_back(time);
  for (const int link : links) appendPose(frames.link_poses, robot.linkPose(link));
  for (const auto& object : frames.objects)
    appendPose(frames.object_poses, scene.worldPose(object, &robot));
}

}  // namespace

ReplayFrames sampleFrames(const RunOutcome& outcome, const RobotModel& robot,
                          const std::vector<int>& links, const MotionLimits& limits, double dt) {
  ReplayFrames frames;
  if (outcome.scene != nullptr) frames.objects = outcome.scene->bodyNames(BodyKind::Movable);
  if (outcome.initial_state != nullptr && (!outcome.solved || outcome.trajectories.empty())) {
    addFrame(frames, 0.0, outcome.initial_state->robot, outcome.initial_state->scene, links);
    return frames;
  }
  double offset = 0.0;
  for (const Trajectory& piece : outcome.trajectories) {
    if (piece.start == nullptr || piece.waypoints.empty()) continue;
    const TimedPath path(piece.waypoints, limitsOf(limits, robot, piece.joint_names));
    const double duration = path.duration();
    if (frames.steps.empty() || frames.steps.back().action != piece.action)
      frames.steps.push_back({piece.action, offset, offset});
    // The first frame of a piece is the last of the one before; only the run's first is new.
    const int first = frames.times.empty() ? 0 : 1;
    const int count = std::max(1, static_cast<int>(std::ceil(duration / dt - 1e-9)));
    for (int k = first; k <= count; ++k) {
      const double tau = std::min(duration, k * dt);
      const Eigen::VectorXd q = path.sample(tau).position;
      RobotState state = piece.start->robot;
      for (std::size_t j = 0; j < piece.joint_names.size(); ++j)
        state.setPosition(piece.joint_names[j], q[static_cast<Eigen::Index>(j)]);
      addFrame(frames, offset + tau, state, piece.start->scene, links);
    }
    offset += duration;
    frames.steps.back().end = offset;
  }
  if (frames.times.empty() && outcome.initial_state != nullptr)
    addFrame(frames, 0.0, outcome.initial_state->robot, outcome.initial_state->scene, links);
  return frames;
}

}  // namespace refinery::app::detail::replay
