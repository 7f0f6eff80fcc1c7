#include "pick_place/symbols.h"

#include <algorithm>
#include <sstream>

#include "refinery/error.h"

namespace refinery {

std::string PickPlaceProblem::goalRegionOf(const std::string& object) const {
  for (const auto& placement : goal) {
    if (placement.object == object) return placement.region;
  }
  return "";
}

bool PickPlaceProblem::reachedFromStart(const std::string& target) const {
  const auto it = arms_reaching.find(target);
  return it != arms_reaching.end() && !it->second.empty();
}

bool PickPlaceProblem::isGoalRegion(const std::string& region) const {
  for (const auto& placement : goal) {
    if (placement.region == region) return true;
  }
  return false;
}

std::string graspSymbol(const std::string& object, const std::string& arm) {
  return "gp_" + object + "_" + arm;
}
std::string putdownSymbol(const std::string& region, const std::string& arm) {
  return "pd_" + region + "_" + arm;
}
std::string baseSymbol(const std::string& target) {
  return "bp_" + target;
}

bool armReaches(const PickPlaceProblem& problem, const std::string& arm,
                const std::string& target) {
  if (reachingBase(problem, target) != startBaseSymbol()) return true;  // the base moves there
  const auto it = problem.arms_reaching.find(target);
  return it == problem.arms_reaching.end() || it->second.count(arm) != 0;
}

std::string reachingBase(const PickPlaceProblem& problem, const std::string& target) {
  if (!problem.base_motion || problem.reachedFromStart(target)) return startBaseSymbol();
  return baseSymbol(target);
}

std::string parameterTypeOf(const std::string& symbol, const std::vector<ArmInfo>& arms) {
  auto armSuffix = [&](const std::string& s) -> std::string {
    for (const auto& arm : arms) {
      const std::string tail = "_" + arm.name;
      if (s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0)
        return arm.name;
    }
    return "";
  };
  if (symbol.rfind("gp_", 0) == 0) return "grasp_pose_" + armSuffix(symbol);
  if (symbol.rfind("pd_", 0) == 0) return "putdown_pose_" + armSuffix(symbol);
  if (symbol.rfind("bp_", 0) == 0) return "base_pose";
  throw Error("'" + symbol +
              "' is not a pose reference of the pick-place domain (gp_, pd_ or bp_)");
}

std::string parameterFamilyOf(const std::string& type) {
  for (const std::string family : {"grasp_pose", "putdown_pose"}) {
    if (type.rfind(family + "_", 0) == 0) return family;
  }
  return type;
}

std::string pickPlaceProblemPddl(const PickPlaceProblem& problem, const std::vector<ArmInfo>& arms,
                                 const std::vector<std::string>& extra_facts) {
  const Scene& scene = *problem.scene;
  const std::vector<std::string> objects = scene.bodyNames(BodyKind::Movable);
  std::vector<std::string> locations;
  for (const auto& placement : problem.goal) {
    if (std::find(locations.begin(), locations.end(), placement.region) == locations.end())
      locations.push_back(placement.region);
  }
  locations.insert(locations.end(), problem.stash_regions.begin(), problem.stash_regions.end());
  std::vector<std::string> bases;
  for (const auto& target : objects) bases.push_back(reachingBase(problem, target));
  for (const auto& target : locations) bases.push_back(reachingBase(problem, target));

  std::ostringstream out;
  out << "(define (problem pick-place-" << problem.goal.front().object
      << ")\n  (:domain pick-place)\n";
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
  out << " - putdown_pose";
  if (!problem.fixed_base) {
    out << "\n    " << startBaseSymbol();
    for (const auto& target : objects) {
      if (reachingBase(problem, target) != startBaseSymbol()) out << " " << baseSymbol(target);
    }
    for (const auto& target : locations) {
      if (reachingBase(problem, target) != startBaseSymbol()) out << " " << baseSymbol(target);
    }
    out << " - base_pose";
  }
  out << ")\n  (:init\n";
  if (!problem.fixed_base) out << "    (robot-at " << startBaseSymbol() << ")\n";
  for (const auto& arm : arms) out << "    (empty " << arm.name << ")\n";
  for (const auto& object : objects) {
    for (const auto& arm : arms) {
      if (!armReaches(problem, arm.name, object)) continue;
      out << "    (grasp-of " << graspSymbol(object, arm.name) << " " << arm.name << " " << object
          << ")\n";
    }
    if (!problem.fixed_base)
      out << "    (reaches " << reachingBase(problem, object) << " " << object << ")\n";
  }
  for (const auto& location : locations) {
    for (const auto& arm : arms) {
      if (!armReaches(problem, arm.name, location)) continue;
      out << "    (putdown-of " << putdownSymbol(location, arm.name) << " " << arm.name << " "
          << location << ")\n";
    }
    if (!problem.fixed_base)
      out << "    (reaches " << reachingBase(problem, location) << " " << location << ")\n";
  }
  // A goal region takes only the object that must go there; the stash regions any other.
  for (const auto& placement : problem.goal)
    out << "    (may-place " << placement.object << " " << placement.region << ")\n";
  for (const auto& object : objects) {
    if (!problem.goalRegionOf(object).empty()) continue;
    for (const auto& stash : problem.stash_regions)
      out << "    (may-place " << object << " " << stash << ")\n";
  }
  for (const auto& fact : extra_facts) out << "    " << fact << "\n";
  out << "  )\n  (:goal ";
  if (problem.goal.size() == 1) {
    out << "(at " << problem.goal.front().object << " " << problem.goal.front().region << ")";
  } else {
    out << "(and";
    for (const auto& placement : problem.goal)
      out << " (at " << placement.object << " " << placement.region << ")";
    out << ")";
  }
  out << "))\n";
  return out.str();
}

}  // namespace refinery
