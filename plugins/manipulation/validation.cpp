#include "manipulation/validation.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "manipulation/operator_support.h"
#include "manipulation/world_sync.h"

namespace refinery {

TrajectoryValidation validateTrajectories(const std::vector<Trajectory>& trajectories,
                                          CollisionWorld& world, const std::vector<ArmInfo>& arms,
                                          double step) {
  TrajectoryValidation out;
  std::map<std::string, std::string> attached;
  for (const Trajectory& t : trajectories) {
    if (!t.start) continue;
    detail::syncWorld(world, attached, *t.start, arms);
    // What the operators noted of the piece: the contacts it was planned with.
    const std::string& object = t.note(detail::kNoteObject);
    const std::string& support = t.note(detail::kNoteSupport);
    const ArmInfo* arm = armOfGroup(arms, t.note(detail::kNoteArmGroup));
    if (arm != nullptr && !object.empty() && (t.phase == "approach" || t.phase == "retreat")) {
      detail::allowHand(world, *arm, object, true);
    }
    if (!object.empty() && (t.phase == "lift" || t.phase == "place")) {
      detail::allowSupports(world, t.start->scene.scene(), object, support, true);
    }
    RobotState state = t.start->robot;
    const JointGroup& group = state.model().group(t.group);
    for (std::size_t i = 0; i + 1 < t.waypoints.size() && out.valid; ++i) {
      const Eigen::VectorXd& a = t.waypoints[i];
      const Eigen::VectorXd& b = t.waypoints[i + 1];
      const int steps =
          std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / step)));
      for (int k = 0; k <= steps; ++k) {
        state.setGroupPositions(group, a + (b - a) * (static_cast<double>(k) / steps));
        world.setRobotState(state);
        ++out.states_checked;
        CollisionReport report;
        if (world.inCollision(&report)) {
          out.valid = false;
          out.first_failure = t.action + " " + t.phase + " segment " + std::to_string(i) + ":";
          for (const auto& c : report.contacts) {
            out.first_failure += " " + c.body_a + " ~ " + c.body_b;
            // How deep tells a graze between two backends' geometry from a real collision.
            if (c.depth > 0.0) {
              std::ostringstream mm;
              mm << std::fixed << std::setprecision(2) << c.depth * 1e3;
              out.first_failure += " (" + mm.str() + " mm deep)";
            }
          }
          break;
        }
      }
    }
    // Leave the world as the next piece's state expects it (sync restores the rest).
    if (arm != nullptr && !object.empty()) detail::allowHand(world, *arm, object, false);
    if (!support.empty()) world.setCollisionAllowed(object, support, false);
    if (!out.valid) return out;
  }
  return out;
}

}  // namespace refinery
