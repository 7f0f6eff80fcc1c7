#pragma once
/// @file
/// The symbols of a pick-and-place problem and its PDDL problem text. Pose references are
/// named after what they refer to: gp_<object>_<arm> (a grasp of the object with the
/// arm), pd_<region>_<arm> (a putdown in the region with the arm), bp_start (where the
/// robot starts) and bp_<object> / bp_<region> (a base pose from which the arms reach it;
/// robots with a base group only).

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "manipulation/problem.h"
#include "refinery/arms.h"
#include "refinery/pddl/problem_builder.h"
#include "refinery/task_planner.h"

namespace refinery {

std::string graspSymbol(const std::string& object, const std::string& arm);
std::string putdownSymbol(const std::string& region, const std::string& arm);
std::string baseSymbol(const std::string& target);  ///< "bp_" + target
inline const char* startBaseSymbol() {
  return "bp_start";
}

/// The parameter type of a pose reference symbol ("gp_can1_left" -> "grasp_pose_left").
std::string parameterTypeOf(const std::string& symbol, const std::vector<ArmInfo>& arms);
/// Whether the problem offers `arm` a grasp or putdown at `target`: it reaches it from the
/// start (arms_reaching), or the target has a base pose of its own (base_targets), or
/// reach was not decided for it (every arm then).
bool armReaches(const ManipulationProblem& problem, const std::string& arm,
                const std::string& target);
/// The base pose symbols from which `arm` may try `target` (empty for a fixed-base robot):
/// bp_start when it reaches it from the start (or reach was not decided), bp_<target>
/// when the target has one.
std::vector<std::string> basesReaching(const ManipulationProblem& problem, const std::string& arm,
                                       const std::string& target);

/// Every PDDL name the problem's text uses (arms, objects, regions, pose references), by
/// its lower-case spelling: PDDL folds case, so a plan comes back lower-cased and is
/// spelled again as the scene writes it (DomainProblem::restoreNames).
std::map<std::string, std::string> pddlSpellings(const ManipulationProblem& problem,
                                                 const std::vector<ArmInfo>& arms);
/// A plan step's arguments spelled through `spellings` (unknown ones are left as they are).
void respell(std::vector<PlanStep>& plan, const std::map<std::string, std::string>& spellings);
/// Throws ConfigError (at `where`) for a scene name PDDL cannot hold (it must start with a
/// letter and have only letters, digits, '-' and '_') and for two names that differ only
/// in case (PDDL would take them for one).
void requirePddlNames(const ManipulationProblem& problem, const std::vector<ArmInfo>& arms,
                      const std::string& where);

/// What a pick-place or stack PDDL problem shares: the typed objects (arms, movable
/// objects, locations, pose references, base poses) and the facts of what is reached from
/// where: (robot-at bp_start), (empty ARM), (grasp-of ...), (putdown-of ...) and
/// (reaches BASE ARM TARGET). `locations` are the regions offered; `putdown_targets` what
/// putdown poses are made for (the locations, and in the stack domain the objects too).
struct ProblemPddlParts {
  std::vector<std::string> objects;
  std::vector<std::string> locations;
  std::vector<std::string> putdown_targets;
};
void addProblemObjects(pddl::ProblemBuilder& out, const ManipulationProblem& problem,
                       const std::vector<ArmInfo>& arms, const ProblemPddlParts& parts);
void addReachFacts(pddl::ProblemBuilder& out, const ManipulationProblem& problem,
                   const std::vector<ArmInfo>& arms, const ProblemPddlParts& parts);

/// The location of `locations` that `object` stands in, in `state` (on its surface, not on
/// another object), or "".
std::string locationHolding(const SceneState& state, const std::string& object,
                            const std::vector<std::string>& locations);
/// The objects that start standing in one of the locations, with that location:
/// object -> location.
std::map<std::string, std::string> initialPlacements(const ManipulationProblem& problem,
                                                     const ProblemPddlParts& parts);
/// (at OBJECT LOCATION) for each of them: such a location is taken until it leaves.
void addInitialPlacements(pddl::ProblemBuilder& out, const ManipulationProblem& problem,
                          const ProblemPddlParts& parts);

/// The PDDL problem (of pick_place.pddl) for `problem` with the given arms, as a tree; the
/// pipeline adds learned failure facts to it.
pddl::Problem pickPlacePddlProblem(const ManipulationProblem& problem,
                                   const std::vector<ArmInfo>& arms);

}  // namespace refinery
