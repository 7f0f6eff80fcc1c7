#pragma once
/// @file
/// Scenario generators for the paper's five scenarios (Chitnis et al. 2016, Sec. VI): a target can
/// on a table, surrounded by obstructions drawn uniformly from a ring of inner radius
/// 0.13 m and outer radius 0.25 m around it; the goal is to put it down on a red square.
///   1–3: 1, 2 or 3 obstructions;
///   4:   1 obstruction, and four fixed posts at right angles around the putdown square,
///        14 cm from its centre, the cross turned from the cardinal directions by up to 45°
///        (not movable, so replanning cannot clear them);
///   5:   1 obstruction, and the robot starts out of reach of the table.
/// (scenario, seed) always gives the same environment.

#include <cstdint>
#include <string>

#include <yaml-cpp/yaml.h>

#include "refinery/config.h"

#include "manipulation/arm_reach.h"
#include "manipulation/problem.h"
#include "manipulation/robot_start.h"

namespace refinery {

struct ScenarioSpec {
  int obstructions = 1;             ///< 0 to 3
  bool cardinal_posts = false;      ///< scenario 4
  bool robot_out_of_reach = false;  ///< scenario 5
  std::uint64_t seed = 1;
  double ring_inner = 0.13;  ///< obstruction ring around the target can (m)
  double ring_outer = 0.25;
  /// The four posts around the goal: their distance from its centre (m), and how far (in
  /// degrees, at most) the cross they form is turned from the cardinal directions, drawn
  /// uniformly per environment (0: exactly cardinal).
  double post_offset = 0.14;
  double post_turn = 0.0;
  /// 0: the fixed layout (pr2_lite's Table I: the target can near the robot's edge of a
  /// table 1 m ahead). Otherwise the layout the paper's geometry gives: the target can's
  /// centre this far ahead of the robot (from its reach, `layout: reach`), the table
  /// centred on it so that the whole obstruction ring lies on the table, the goal square
  /// and stash spots where they are beside the can in the fixed layout.
  double target_x = 0.0;
  /// The table's legs (m): the fixed layout's 0.6 (a top 0.8 m above the floor), lower in
  /// the reach layout for a robot whose shoulders are lower (readGeneratorKeys).
  double table_legs = 0.6;
};

/// The spec of paper scenario `number` (1–5). Throws ConfigError for another number.
ScenarioSpec paperScenario(int number, std::uint64_t seed);

/// Builds the environment, the robot started as `start` says (robot_start.h; its default,
/// for tests without a robot, sets only the base). Deterministic in the spec. Throws
/// ConfigError for scenario 5 (robot_out_of_reach) on a fixed-base robot: it needs base motion.
ManipulationProblem generateScenario(const ScenarioSpec& spec, const RobotStart& start = {});

/// Reads a config's `problem:` mapping: `{scenario: paper, number: 1..5, seed: N}`,
/// `{scenario: obstructed_pick_place, obstructions: 2, cardinal_posts: false, post_offset:
/// 0.14, post_turn: 0, robot_out_of_reach: false, seed: N}`, or `{scene: FILE, goal:
/// [{object: mug, region: shelf}, ...], stash_regions: [...]}` (`object:` and `region:`
/// alone are shorthand for a goal of one placement; paths relative to `config_dir`).
/// Unknown keys are errors. Whether the base moves is not read: reach.h decides it.
/// The generators start `robot` as robot_start.h says (`arm_state: NAME` picks the arms'
/// state) and take `layout: fixed` (default) or `layout: reach` (readGeneratorKeys).
ManipulationProblem problemFromConfig(const YAML::Node& problem, const std::string& config_file,
                                      const std::string& config_dir, std::uint64_t run_seed,
                                      const GeneratorRobot& robot = {});

/// What the keys every generator shares give: the robot's start and where the table goes.
struct GeneratorKeys {
  RobotStart start;
  /// 0 for `layout: fixed`; for `layout: reach`, how far ahead of the robot its arms (their
  /// reach in `start`, arm_reach.h) reach the middle of the object (of height
  /// `object_height`) standing on the table with 88% of their stretched length.
  double target_x = 0.0;
  /// The table's legs: 0.6 m (a top at 0.8 m), but in the reach layout no higher than puts
  /// the top at the lowest shoulder (a Panda on the floor reaches little above its shoulder).
  double table_legs = 0.6;
};

/// Reads `arm_state:` and `layout:` of a generator's `problem:` mapping. A ConfigError at
/// the key for a state an arm lacks, an unknown layout, `layout: reach` without a robot
/// model or with arms that do not reach the object on the table.
GeneratorKeys readGeneratorKeys(ConfigReader& reader, const GeneratorRobot& robot,
                                double object_height);

/// The geometry every generated scenario shares (world frame: the robot starts at the
/// origin facing +x; the table's centre is 1 m ahead).
struct PaperTableLayout {
  double table_x = 1.0;
  double table_depth = 0.65;  ///< along x
  double table_width = 1.5;   ///< along y
  double table_thickness = 0.2;
  double table_legs = 0.6;
  double can_radius = 0.05;
  double can_height = 0.25;
};

/// Adds the paper's table ("table", centred `table_x` ahead of the origin) to `builder`.
void addPaperTable(SceneBuilder& builder, const PaperTableLayout& layout = {});
/// The scene file of a config's `scene:` key (relative to `config_dir`); a missing file is
/// a ConfigError located at the key.
std::shared_ptr<const Scene> loadSceneAt(ConfigReader& reader, const std::string& config_dir);

}  // namespace refinery
