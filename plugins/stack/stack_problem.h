#pragma once
/// @file
/// A stacking problem: the pick-place problem's scene, spare regions and reach, and a goal
/// of (on top below) facts, e.g. a tower. Read from a config's `problem:` mapping:
///   {scenario: tower, blocks: 3, seed: N}  — blocks on the paper's table, build them into one
///                                           tower (block1 on block2 on ... on blockN);
///                                           `layout: reach` and `arm_state:` as the
///                                           pick-place generators (scenarios.h);
///   {scene: FILE, tower: [top, ..., bottom]} — a scene file and the tower to build;
///   {scene: FILE, tower: [...], region: R}    — the same, its bottom ending in region R
///                                           (a Tower of Hanoi's last peg).
/// (scenario, seed) always gives the same environment.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "manipulation/problem.h"
#include "manipulation/scenarios.h"
#include "refinery/arms.h"
#include "refinery/pddl/ast.h"

namespace refinery {

struct StackProblem {
  ManipulationProblem base;  ///< scene, spare regions, reach; its placements are empty
  std::vector<std::pair<std::string, std::string>> on;  ///< (top, below) pairs of the goal
};

/// Reads the `problem:` mapping (see the file comment) for `robot`. Throws ConfigError naming
/// the key.
StackProblem stackProblemFromConfig(const YAML::Node& problem, const std::string& config_file,
                                    const std::string& config_dir, std::uint64_t run_seed,
                                    const GeneratorRobot& robot = {});

/// `blocks` blocks (cylinders) on the paper's table, apart from each other, and two spare
/// spots; the goal is the tower block1 on block2 on ... on blockN. The robot starts as
/// `keys.start` says. `keys.target_x` 0: the fixed layout (the table 1 m ahead); otherwise
/// the blocks' centre this far ahead of the robot, the table centred on them, at the height
/// `keys.table_legs` gives, and the spare spots moved along (`layout: reach`).
StackProblem generateTower(int blocks, std::uint64_t seed, const GeneratorKeys& keys = {});

/// The PDDL problem (of stack.pddl), as a tree; the pipeline adds learned facts to it.
pddl::Problem stackPddlProblem(const StackProblem& problem, const std::vector<ArmInfo>& arms);

}  // namespace refinery
