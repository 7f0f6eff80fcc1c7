#include "pictures/picture_hints.h"

#include <algorithm>
#include <map>

namespace refinery::app {

namespace {

void addOnce(std::vector<std::string>& names, const std::string& name) {
  if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
}

/// Every atom of a goal, in order.
void goalAtoms(const pddl::Condition& condition, std::vector<const pddl::Atom*>& out) {
  if (condition.kind == pddl::Condition::Kind::Atom) out.push_back(&condition.atom);
  for (const auto& child : condition.children) goalAtoms(child, out);
}

}  // namespace

PictureHints pictureHintsOf(const pddl::Problem& problem, const Scene& scene) {
  std::map<std::string, std::string> movable;  // lower case -> as the scene writes it
  for (const auto& body : scene.bodies())
    if (body.kind == BodyKind::Movable) movable[pddl::foldCase(body.name)] = body.name;
  std::map<std::string, std::string> regions;
  for (const auto& region : scene.regions()) regions[pddl::foldCase(region.name)] = region.name;

  PictureHints hints;
  std::vector<const pddl::Atom*> atoms;
  goalAtoms(problem.goal, atoms);
  for (const pddl::Atom* atom : atoms) {
    for (const auto& arg : atom->args) {
      const std::string name = pddl::foldCase(arg);
      if (const auto it = movable.find(name); it != movable.end())
        addOnce(hints.goal_objects, it->second);
      if (const auto it = regions.find(name); it != regions.end())
        addOnce(hints.goal_regions, it->second);
    }
  }
  for (const auto& object : problem.objects) {
    const auto it = regions.find(pddl::foldCase(object.name));
    if (it == regions.end()) continue;
    if (std::find(hints.goal_regions.begin(), hints.goal_regions.end(), it->second) ==
        hints.goal_regions.end())
      addOnce(hints.spare_regions, it->second);
  }
  return hints;
}

}  // namespace refinery::app
