#pragma once
// Helpers the pick-place operators share across their files (operators.cpp,
// move_base_operator.cpp); private to this folder.

#include <optional>
#include <string>
#include <vector>

#include "manipulation/operators.h"

namespace refinery::detail {

/// The contacts of `report` as "a ~ b, ...", for a failure's detail.
std::string describe(const CollisionReport& report);

/// Calls the motion planner, timing it; fills the diagnosis of what is in the way when
/// the planner itself could not say (a straight-line check of the same motion).
MotionPlanResult planMotion(ManipulationResources& res, const std::string& group,
                            const RobotState& start, const Eigen::VectorXd& goal,
                            OperatorResult& out);

/// The notes (Trajectory::notes) the manipulation domains keep on their pieces: the object
/// a piece handles, the arm (its SRDF group) that handles it, and the object it leaves
/// (lift) or is put onto (place) where that is not a table. validation.cpp reads them.
inline constexpr const char* kNoteObject = "object";
inline constexpr const char* kNoteArmGroup = "arm_group";
inline constexpr const char* kNoteSupport = "support";

/// True when a straight piece's collision involves the robot beyond the arm's hand (its
/// elbow, forearm, shoulder, the other arm, the torso): where those are is the IK
/// solution's choice, not the pose's, and another solution may pass free. A hand or a held
/// object in the way is the pose's fault, which no other solution mends.
bool postureCollision(const CollisionReport& report, const RobotModel& robot, const ArmInfo& arm);

/// `state` with the arm's variables drawn uniformly within their limits: the seed of an IK
/// solution other than the one nearest where the arm is (OperatorSettings::posture_retries).
RobotState randomArmSeed(RobotState state, const JointGroup& group, Rng& rng);

/// How a step's IK and its first straight piece came out (solveWithPostureRetries).
struct PieceResult {
  bool ik_solved = false;              ///< false: no IK solution nearest where the arm is
  std::optional<CollisionReport> hit;  ///< the piece's collision at the last solution tried
};

/// Solves a grasp's or a putdown's IK (`solve(seed)` sets the step's states from `seed`,
/// false when IK fails) and checks its first straight piece (`check()`), at the solution
/// nearest where the arm is and then, while the piece's collision is the arm's posture
/// (postureCollision), at solutions from up to OperatorSettings::posture_retries random
/// seeds. A random seed without a solution is skipped.
template <class Solve, class Check>
PieceResult solveWithPostureRetries(ManipulationResources& res, const RobotState& start,
                                    const ArmInfo& arm, Solve&& solve, Check&& check) {
  const JointGroup& group = start.model().group(arm.group);
  PieceResult result;
  for (int attempt = 0; attempt <= res.settings.posture_retries; ++attempt) {
    if (!solve(attempt == 0 ? start : randomArmSeed(start, group, res.rng))) {
      if (attempt == 0) return result;
      continue;
    }
    result.ik_solved = true;
    result.hit = check();
    if (!result.hit || !postureCollision(*result.hit, start.model(), arm)) break;
  }
  return result;
}

/// A trajectory of `group` through `waypoints`, starting from `robot` among `scene` (whose
/// attachments it records).
Trajectory makeTrajectory(const std::string& action, const std::string& phase,
                          const RobotState& robot, const SceneState& scene,
                          const std::string& group, std::vector<Eigen::VectorXd> waypoints,
                          const std::string& object = "", const std::string& arm_group = "");

/// Sets `arm`'s joints in `robot` to the SRDF group_state `state` of its group.
void setArmState(RobotState& robot, const ArmInfo& arm, const std::string& state);

/// Adds the work counted in `from` (planner calls and time, straight pieces, collision
/// checks) to `to`.
void addCounts(OperatorResult& to, const OperatorResult& from);

}  // namespace refinery::detail
