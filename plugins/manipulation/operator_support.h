#pragma once
// Helpers the pick-place operators share across their files (operators.cpp,
// move_base_operator.cpp); private to this folder.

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

/// A trajectory of `group` through `waypoints`, starting from `robot` among `scene` (whose
/// attachments it records).
Trajectory makeTrajectory(const std::string& action, const std::string& phase,
                          const RobotState& robot, const SceneState& scene,
                          const std::string& group, std::vector<Eigen::VectorXd> waypoints,
                          const std::string& object = "", const std::string& arm_group = "");

}  // namespace refinery::detail
