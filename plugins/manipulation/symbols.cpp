#include "manipulation/symbols.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

#include "refinery/error.h"

namespace refinery {

std::string ManipulationProblem::goalRegionOf(const std::string& object) const {
  for (const auto& placement : goal) {
    if (placement.object == object) return placement.region;
  }
  return "";
}

bool ManipulationProblem::reachedFromStart(const std::string& target) const {
  const auto it = arms_reaching.find(target);
  return it != arms_reaching.end() && !it->second.empty();
}

bool ManipulationProblem::isGoalRegion(const std::string& region) const {
  for (const auto& placement : goal) {
    if (placement.region == region) return true;
  }
  return false;
}

std::vector<std::string> ManipulationProblem::locations() const {
  std::vector<std::string> out;
  for (const auto& placement : goal) {
    if (std::find(out.begin(), out.end(), placement.region) == out.end())
      out.push_back(placement.region);
  }
  out.insert(out.end(), stash_regions.begin(), stash_regions.end());
  return out;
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

bool armReaches(const ManipulationProblem& problem, const std::string& arm,
                const std::string& target) {
  if (problem.hasBaseTarget(target)) return true;  // from its own base pose, every arm
  const auto it = problem.arms_reaching.find(target);
  if (it == problem.arms_reaching.end()) return problem.unreachable.count(target) == 0;
  return it->second.count(arm) != 0;
}

std::vector<std::string> basesReaching(const ManipulationProblem& problem, const std::string& arm,
                                       const std::string& target) {
  if (problem.fixed_base) return {};
  std::vector<std::string> bases;
  const auto it = problem.arms_reaching.find(target);
  const bool undecided =
      it == problem.arms_reaching.end() && problem.unreachable.count(target) == 0;
  if (undecided || (it != problem.arms_reaching.end() && it->second.count(arm) != 0))
    bases.push_back(startBaseSymbol());
  if (problem.hasBaseTarget(target)) bases.push_back(baseSymbol(target));
  return bases;
}

namespace {

/// Every name of the problem's PDDL that comes from the scene or the robot.
std::vector<std::string> sceneNames(const ManipulationProblem& problem,
                                    const std::vector<ArmInfo>& arms) {
  std::vector<std::string> names;
  for (const auto& arm : arms) names.push_back(arm.name);
  for (const auto& name : problem.scene->bodyNames(BodyKind::Movable)) names.push_back(name);
  for (const auto& region : problem.scene->regions()) names.push_back(region.name);
  return names;
}

bool validPddlName(const std::string& name) {
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name.front()))) return false;
  return std::all_of(name.begin(), name.end(),
                     [](unsigned char c) { return std::isalnum(c) != 0 || c == '-' || c == '_'; });
}

}  // namespace

std::map<std::string, std::string> pddlSpellings(const ManipulationProblem& problem,
                                                 const std::vector<ArmInfo>& arms) {
  std::map<std::string, std::string> spellings;
  auto add = [&](const std::string& name) { spellings.emplace(pddl::foldCase(name), name); };
  for (const auto& arm : arms) add(arm.name);
  for (const auto& name : sceneNames(problem, {})) {  // the targets: objects and regions
    add(name);
    add(baseSymbol(name));
    for (const auto& arm : arms) {
      add(graspSymbol(name, arm.name));
      add(putdownSymbol(name, arm.name));
    }
  }
  return spellings;
}

void respell(std::vector<PlanStep>& plan, const std::map<std::string, std::string>& spellings) {
  for (PlanStep& step : plan) {
    for (std::string& argument : step.arguments) {
      const auto it = spellings.find(pddl::foldCase(argument));
      if (it != spellings.end()) argument = it->second;
    }
  }
}

void requirePddlNames(const ManipulationProblem& problem, const std::vector<ArmInfo>& arms,
                      const std::string& where) {
  std::map<std::string, std::string> seen;  // lower-case -> as written
  for (const auto& name : sceneNames(problem, arms)) {
    if (!validPddlName(name)) {
      throw ConfigError(where + ": the name '" + name +
                        "' cannot be a PDDL name: it must start with a letter and have only "
                        "letters, digits, '-' and '_'");
    }
    const auto [it, fresh] = seen.emplace(pddl::foldCase(name), name);
    if (!fresh && it->second != name) {
      throw ConfigError(where + ": the names '" + it->second + "' and '" + name +
                        "' differ only in case, and PDDL does not tell them apart; rename one");
    }
  }
}

void addProblemObjects(pddl::ProblemBuilder& out, const ManipulationProblem& problem,
                       const std::vector<ArmInfo>& arms, const ProblemPddlParts& parts) {
  std::vector<std::string> arm_names;
  for (const auto& arm : arms) arm_names.push_back(arm.name);
  std::vector<std::string> grasps;
  for (const auto& object : parts.objects)
    for (const auto& arm : arms) grasps.push_back(graspSymbol(object, arm.name));
  std::vector<std::string> putdowns;
  for (const auto& target : parts.putdown_targets)
    for (const auto& arm : arms) putdowns.push_back(putdownSymbol(target, arm.name));
  out.objects(arm_names, "arm")
      .objects(parts.objects, "obj")
      .objects(parts.locations, "location")
      .objects(grasps, "grasp_pose")
      .objects(putdowns, "putdown_pose");
  if (!problem.fixed_base) {
    std::vector<std::string> bases{startBaseSymbol()};
    std::vector<std::string> written;
    for (const auto* list : {&parts.objects, &parts.putdown_targets}) {
      for (const auto& target : *list) {
        if (!problem.hasBaseTarget(target) ||
            std::find(written.begin(), written.end(), target) != written.end())
          continue;
        written.push_back(target);
        bases.push_back(baseSymbol(target));
      }
    }
    out.objects(bases, "base_pose");
  }
}

void addReachFacts(pddl::ProblemBuilder& out, const ManipulationProblem& problem,
                   const std::vector<ArmInfo>& arms, const ProblemPddlParts& parts) {
  if (!problem.fixed_base) out.fact("robot-at", {startBaseSymbol()});
  for (const auto& arm : arms) out.fact("empty", {arm.name});
  // An object is both grasped and stacked onto (stack): its reach facts are stated once.
  std::set<std::string> reach_written;
  auto reach = [&](const std::string& target, const char* predicate,
                   std::string (*symbol)(const std::string&, const std::string&)) {
    for (const auto& arm : arms) {
      if (!armReaches(problem, arm.name, target)) continue;
      out.fact(predicate, {symbol(target, arm.name), arm.name, target});
      if (!reach_written.insert(arm.name + " " + target).second) continue;
      for (const auto& base : basesReaching(problem, arm.name, target))
        out.fact("reaches", {base, arm.name, target});
    }
  };
  for (const auto& object : parts.objects) reach(object, "grasp-of", graspSymbol);
  if (!problem.fixed_base) {
    for (const auto& object : parts.objects) out.fact("unmoved", {object});
  }
  for (const auto& target : parts.putdown_targets) reach(target, "putdown-of", putdownSymbol);
}

std::string locationHolding(const SceneState& state, const std::string& object,
                            const std::vector<std::string>& locations) {
  const Scene& scene = state.scene();
  const Pose pose = state.pose(object);
  const double bottom = pose.translation().z() - scene.body(object).bottom_offset;
  for (const auto& location : locations) {
    const SceneRegion& region = scene.region(location);
    const Eigen::Vector3d on_surface(pose.translation().x(), pose.translation().y(),
                                     region.pose.translation().z());
    // Standing on the region's surface (2 cm forgive a resting pose's rounding).
    if (std::abs(bottom - on_surface.z()) < 0.02 && region.contains(on_surface, 0.01))
      return location;
  }
  return "";
}

std::map<std::string, std::string> initialPlacements(const ManipulationProblem& problem,
                                                     const ProblemPddlParts& parts) {
  const SceneState initial(problem.scene);
  std::map<std::string, std::string> placements;
  for (const auto& object : parts.objects) {
    std::string location = locationHolding(initial, object, parts.locations);
    if (!location.empty()) placements[object] = std::move(location);
  }
  return placements;
}

void addInitialPlacements(pddl::ProblemBuilder& out, const ManipulationProblem& problem,
                          const ProblemPddlParts& parts) {
  const auto placements = initialPlacements(problem, parts);
  for (const auto& object : parts.objects) {  // in the scene's order
    const auto it = placements.find(object);
    if (it != placements.end()) out.fact("at", {object, it->second});
  }
}

pddl::Problem pickPlacePddlProblem(const ManipulationProblem& problem,
                                   const std::vector<ArmInfo>& arms) {
  ProblemPddlParts parts;
  parts.objects = problem.scene->bodyNames(BodyKind::Movable);
  parts.locations = problem.locations();
  parts.putdown_targets = parts.locations;

  pddl::ProblemBuilder out("pick-place-" + problem.goal.front().object, "pick-place",
                           "generated problem (" + problem.description + ")");
  addProblemObjects(out, problem, arms, parts);
  addReachFacts(out, problem, arms, parts);
  addInitialPlacements(out, problem, parts);
  // A goal region takes only the object that must go there; the stash regions any object,
  // one that a goal places too (it may have to make way and come back: non-monotonic).
  for (const auto& placement : problem.goal)
    out.fact("may-place", {placement.object, placement.region});
  for (const auto& object : parts.objects) {
    for (const auto& stash : problem.stash_regions) out.fact("may-place", {object, stash});
  }
  for (const auto& placement : problem.goal) out.goal("at", {placement.object, placement.region});
  return out.problem();
}

}  // namespace refinery
