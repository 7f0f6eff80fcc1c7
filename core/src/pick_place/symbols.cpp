#include "refinery/pick_place/symbols.h"

#include <sstream>

namespace refinery {

std::string graspSymbol(const std::string& object, const std::string& arm) {
  return "gp_" + object + "_" + arm;
}
std::string putdownSymbol(const std::string& region, const std::string& arm) {
  return "pd_" + region + "_" + arm;
}
std::string baseSymbol(const std::string& target) {
  return "bp_" + target;
}

std::string pickPlaceProblemPddl(const PickPlaceProblem& problem, const std::vector<ArmInfo>& arms,
                                 const std::vector<std::string>& extra_facts) {
  const Scene& scene = *problem.scene;
  const std::vector<std::string> objects = scene.bodyNames(BodyKind::Movable);
  std::vector<std::string> locations{problem.goal_region};
  locations.insert(locations.end(), problem.stash_regions.begin(), problem.stash_regions.end());

  std::ostringstream out;
  out << "(define (problem pick-place-" << problem.target_object << ")\n  (:domain pick-place)\n";
  out << "  (:objects";
  for (const auto& arm : arms) out << " " << arm.name;
  out << " - arm\n   ";
  for (const auto& object : objects) out << " " << object;
  out << " - obj\n   ";
  for (const auto& location : locations) out << " " << location;
  out << " - location\n   ";
  for (const auto& object : objects)
    for (const auto& arm : arms) out << " " << graspSymbol(object, arm.name);
  out << " - grasp_pose\n   ";
  for (const auto& location : locations)
    for (const auto& arm : arms) out << " " << putdownSymbol(location, arm.name);
  out << " - putdown_pose\n    " << startBaseSymbol();
  if (problem.base_motion) {
    for (const auto& object : objects) out << " " << baseSymbol(object);
    for (const auto& location : locations) out << " " << baseSymbol(location);
  }
  out << " - base_pose)\n";

  out << "  (:init\n    (robot-at " << startBaseSymbol() << ")\n";
  for (const auto& arm : arms) out << "    (empty " << arm.name << ")\n";
  for (const auto& object : objects) {
    for (const auto& arm : arms)
      out << "    (grasp-of " << graspSymbol(object, arm.name) << " " << arm.name << " " << object
          << ")\n";
    out << "    (reaches " << (problem.base_motion ? baseSymbol(object) : startBaseSymbol()) << " "
        << object << ")\n";
  }
  for (const auto& location : locations) {
    for (const auto& arm : arms)
      out << "    (putdown-of " << putdownSymbol(location, arm.name) << " " << arm.name << " "
          << location << ")\n";
    out << "    (reaches " << (problem.base_motion ? baseSymbol(location) : startBaseSymbol())
        << " " << location << ")\n";
  }
  // The goal region takes only the object that must go there; the stash regions any other.
  out << "    (may-place " << problem.target_object << " " << problem.goal_region << ")\n";
  for (const auto& object : objects) {
    if (object == problem.target_object) continue;
    for (const auto& stash : problem.stash_regions)
      out << "    (may-place " << object << " " << stash << ")\n";
  }
  for (const auto& fact : extra_facts) out << "    " << fact << "\n";
  out << "  )\n  (:goal (at " << problem.target_object << " " << problem.goal_region << ")))\n";
  return out.str();
}

}  // namespace refinery
