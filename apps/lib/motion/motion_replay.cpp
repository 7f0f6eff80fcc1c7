#include "motion/motion_replay.h"

#include <iomanip>
#include <memory>
#include <sstream>

#include "pictures/replay/replay_data.h"
#include "pictures/replay/replay_page.h"
#include "refinery/pipeline.h"
#include "refinery/run_config.h"
#include "refinery/trajectory_timing.h"

namespace refinery::app {

std::string renderMotionReplay(const MotionQuery& query, const ResolvedQuery& resolved,
                               const MotionAnswer& answer) {
  // The query as a one-step run, which is what the replay draws.
  RunOutcome outcome;
  outcome.scene = resolved.scene;
  const auto start = std::make_shared<const GeometricState>(
      GeometricState{resolved.start, SceneState(resolved.scene)});
  outcome.initial_state = std::make_unique<GeometricState>(*start);
  outcome.solved = answer.result.solved();
  outcome.status = outcome.solved ? RunStatus::Solved : RunStatus::RefinementFailed;
  outcome.message = answer.result.message;
  outcome.plan = {PlanStep{"motion", {answer.group}}};
  const TimingSettings timing;  // the URDF's velocities, the default accelerations
  const MotionLimits limits = robotTimingLimits(*resolved.robot, timing);
  if (outcome.solved) {
    Trajectory piece;
    piece.action = outcome.plan.front().toString();
    piece.phase = "transit";
    piece.group = answer.group;
    piece.joint_names = answer.variables;
    piece.waypoints = answer.result.path;
    piece.start = start;
    timeTrajectory(piece, *resolved.robot, limits);
    outcome.trajectories.push_back(std::move(piece));
    GeometricState end = *start;
    for (std::size_t i = 0; i < answer.variables.size(); ++i)
      end.robot.setPosition(answer.variables[i],
                            answer.result.path.back()[static_cast<Eigen::Index>(i)]);
    outcome.final_state = std::make_unique<GeometricState>(std::move(end));
  }

  std::ostringstream seconds;
  seconds << std::setprecision(3) << answer.result.planning_time_s;
  ReplayInput input;
  input.outcome = &outcome;
  input.robot = resolved.robot.get();
  input.urdf = query.robot;
  input.limits = limits;
  input.title = std::string(toString(answer.result.status)) + " \xc2\xb7 " + answer.group +
                " \xc2\xb7 " + query.planner.plugin + " in " + query.collision.plugin;
  input.subtitle =
      (query.scene.empty() ? std::string("empty scene") : query.scene.filename().string()) +
      (query.request.empty() ? "" : " \xc2\xb7 " + query.request.filename().string()) +
      " \xc2\xb7 planning " + seconds.str() + " s";
  return renderReplayPage(replayJson(input));
}

}  // namespace refinery::app
