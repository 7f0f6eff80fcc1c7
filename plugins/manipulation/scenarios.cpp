#include "manipulation/scenarios.h"

#include <cmath>
#include <filesystem>

#include "refinery/config.h"
#include "refinery/error.h"
#include "refinery/rng.h"

namespace refinery {

namespace {

// Where things go on the paper's table (world frame, metres), in the fixed layout; the
// reach layout moves them all along x (ScenarioSpec::target_x). The target can sits near the
// robot's edge of the table, the putdown square to its right, the stash spots (where
// obstructions may be put out of the way) to its left, all within reach of the left arm
// (and the can of the right arm too) from the robot's start 1 m from the table's centre.
constexpr double kCanXMin = 0.74, kCanXMax = 0.80;
constexpr double kCanYMin = 0.0, kCanYMax = 0.15;
const Eigen::Vector2d kGoalCentre(0.80, -0.24);
constexpr double kGoalSize = 0.12;
constexpr double kPostRadius = 0.012;
constexpr double kPostHeight = 0.30;
const Eigen::Vector2d kStashCentres[] = {{0.76, 0.44}, {0.89, 0.40}, {0.76, 0.58}};
constexpr double kStashSize = 0.12;
// Clearances that keep a generated scene physically sensible.
constexpr double kCanClearance = 0.12;    // between can centres
constexpr double kGoalClearance = 0.16;   // obstruction centre to the goal's centre
constexpr double kStashClearance = 0.12;  // obstruction centre to a stash spot
constexpr double kEdgeMargin = 0.06;      // can centre to the table's edge
constexpr double kOutOfReachBaseX = -0.6;
// `layout: reach`: the can's centre where the arms reach with this much of their stretched
// length. Closer in (80% was tried), the real PR2's elbow hits the table's near edge on the
// approach and its upper arm the torso on the place; 88% solved scenario 1's seeds 1-6.
constexpr double kReachFraction = 0.88;
// The shortest legs the reach layout gives the table (a robot with its shoulders this low).
constexpr double kMinLegs = 0.05;

bool onTable(const PaperTableLayout& table, const Eigen::Vector2d& p) {
  return p.x() >= table.table_x - table.table_depth / 2 + kEdgeMargin &&
         p.x() <= table.table_x + table.table_depth / 2 - kEdgeMargin &&
         std::abs(p.y()) <= table.table_width / 2 - kEdgeMargin;
}

/// `{scene: FILE, goal: [...] | object: O, region: R, stash_regions: [...]}`.
ManipulationProblem sceneProblem(ConfigReader& reader, const std::string& config_dir) {
  ManipulationProblem problem;
  problem.scene = loadSceneAt(reader, config_dir);
  const Scene& scene = *problem.scene;
  if (reader.has("goal") && (reader.has("object") || reader.has("region"))) {
    reader.fail("give either 'goal' (a list of placements) or 'object' and 'region', not both");
  }
  const auto checkPlacement = [&](ConfigReader& at, const Placement& p) {
    if (scene.bodyIndex(p.object) < 0 || scene.body(p.object).kind != BodyKind::Movable)
      at.failAt("object", "'" + p.object + "' is not a movable object of the scene");
    if (scene.findRegion(p.region) == nullptr)
      at.failAt("region", "'" + p.region + "' is not a region of the scene");
  };
  problem.goal.clear();
  if (reader.has("goal")) {
    const YAML::Node goal = reader.child("goal");
    if (!goal.IsSequence() || goal.size() == 0)
      reader.failAt("goal", "expected a list of placements such as [{object: mug, region: spot}]");
    for (std::size_t i = 0; i < goal.size(); ++i) {
      ConfigReader item(goal[i], reader.file(),
                        reader.qualified("goal") + "[" + std::to_string(i) + "]");
      if (!goal[i].IsMap()) item.fail("expected a placement such as {object: mug, region: spot}");
      Placement p{item.require<std::string>("object"), item.require<std::string>("region")};
      item.finish();
      checkPlacement(item, p);
      for (const auto& other : problem.goal) {
        if (other.object == p.object) item.failAt("object", "'" + p.object + "' is placed twice");
        if (other.region == p.region) item.failAt("region", "'" + p.region + "' takes two objects");
      }
      problem.goal.push_back(p);
    }
  } else {
    Placement p{reader.get<std::string>("object", "can1"),
                reader.get<std::string>("region", "target")};
    checkPlacement(reader, p);
    problem.goal.push_back(p);
  }
  problem.stash_regions = reader.get<std::vector<std::string>>("stash_regions", {});
  reader.finish();
  if (problem.stash_regions.empty()) {
    for (const auto& region : scene.regions()) {
      if (!problem.isGoalRegion(region.name)) problem.stash_regions.push_back(region.name);
    }
  }
  for (const auto& name : problem.stash_regions) {
    if (scene.findRegion(name) == nullptr || problem.isGoalRegion(name)) {
      reader.failAt("stash_regions",
                    "'" + name + "' is not a region of the scene other than a goal");
    }
  }
  problem.description = "scene " + scene.sourceFile().filename().string();
  return problem;
}

}  // namespace

void addPaperTable(SceneBuilder& builder, const PaperTableLayout& layout) {
  TableSpec table;
  table.top = Eigen::Vector2d(layout.table_depth, layout.table_width);
  table.thickness = layout.table_thickness;
  table.height = layout.table_legs;
  builder.addTable("table", table, Pose(Eigen::Translation3d(layout.table_x, 0.0, 0.0)));
}

std::shared_ptr<const Scene> loadSceneAt(ConfigReader& reader, const std::string& config_dir) {
  const std::filesystem::path file = reader.getPath("scene", config_dir, true);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    reader.failAt("scene", "file not found: " + file.string());
  return Scene::load(file);
}

ScenarioSpec paperScenario(int number, std::uint64_t seed) {
  ScenarioSpec spec;
  spec.seed = seed;
  switch (number) {
    case 1: spec.obstructions = 1; break;
    case 2: spec.obstructions = 2; break;
    case 3: spec.obstructions = 3; break;
    case 4:
      // Four posts at right angles around the putdown, the cross turned by up to 45°: the
      // hand-coded putdowns, which come only from the cardinal directions, find a way in
      // only when the cross is turned far enough (about 30% of environments, where the
      // paper's baseline solved 33%); the diagonals between the posts stay open.
      spec.obstructions = 1;
      spec.cardinal_posts = true;
      spec.post_turn = 45.0;
      break;
    case 5:
      spec.obstructions = 1;
      spec.robot_out_of_reach = true;
      break;
    default:
      throw ConfigError("paper scenario " + std::to_string(number) + " does not exist (1 to 5)");
  }
  return spec;
}

ManipulationProblem generateScenario(const ScenarioSpec& spec, const RobotStart& start) {
  if (spec.robot_out_of_reach && !start.mobile_base)
    throw ConfigError("scenario: the robot starts out of reach, but it has no base to move");
  if (spec.obstructions < 0 || spec.obstructions > 3) {
    throw ConfigError("scenario: obstructions must be 0 to 3, got " +
                      std::to_string(spec.obstructions));
  }
  if (!(spec.ring_inner > 0.0) || !(spec.ring_outer > spec.ring_inner)) {
    throw ConfigError("scenario: the obstruction ring needs 0 < inner < outer radius");
  }
  PaperTableLayout layout;
  // The reach layout moves the can to target_x and everything beside it along, and centres
  // the table on the can (the fixed layout: no shift, the table 1 m ahead).
  const double shift = spec.target_x > 0.0 ? spec.target_x - (kCanXMin + kCanXMax) / 2 : 0.0;
  if (spec.target_x > 0.0) layout.table_x = spec.target_x;
  layout.table_legs = spec.table_legs;
  const Eigen::Vector2d goal_centre = kGoalCentre + Eigen::Vector2d(shift, 0.0);
  std::vector<Eigen::Vector2d> stash_centres;
  for (const auto& stash : kStashCentres)
    stash_centres.push_back(stash + Eigen::Vector2d(shift, 0.0));
  Rng rng = Rng(spec.seed).fork("scenario");
  SceneBuilder builder;
  addPaperTable(builder, layout);

  const Shape can = Shape::cylinder(layout.can_radius, layout.can_height);
  const Eigen::Vector2d target(rng.uniform(kCanXMin + shift, kCanXMax + shift),
                               rng.uniform(kCanYMin, kCanYMax));
  builder.addMovable("can1", can, builder.poseOn("table", can, target.x(), target.y()));

  builder.addRegionOn("target", "table", goal_centre.x(), goal_centre.y(),
                      Eigen::Vector2d(kGoalSize, kGoalSize));
  std::vector<Eigen::Vector2d> posts;
  if (spec.cardinal_posts) {
    const Shape post = Shape::cylinder(kPostRadius, kPostHeight);
    int index = 1;
    const double max_turn = spec.post_turn * M_PI / 180.0;
    const double turn = max_turn > 0 ? rng.uniform(-max_turn, max_turn) : 0.0;
    for (int k = 0; k < 4; ++k) {
      const double angle = k * M_PI / 2 + turn;
      const Eigen::Vector2d p =
          goal_centre + spec.post_offset * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      posts.push_back(p);
      builder.addFixed("post" + std::to_string(index++), post,
                       builder.poseOn("table", post, p.x(), p.y()));
    }
  }
  ManipulationProblem problem;
  for (int i = 0; i < spec.obstructions; ++i) {
    const std::string name = "stash" + std::to_string(i + 1);
    builder.addRegionOn(name, "table", stash_centres[i].x(), stash_centres[i].y(),
                        Eigen::Vector2d(kStashSize, kStashSize));
    problem.stash_regions.push_back(name);
  }

  std::vector<Eigen::Vector2d> cans{target};
  for (int i = 0; i < spec.obstructions; ++i) {
    // Uniform over the ring's area (radius by inverse CDF), rejected until it fits.
    bool placed = false;
    for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
      const double r = std::sqrt(
          rng.uniform(spec.ring_inner * spec.ring_inner, spec.ring_outer * spec.ring_outer));
      const double angle = rng.uniform(-M_PI, M_PI);
      const Eigen::Vector2d p = target + r * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      bool fits = onTable(layout, p) && (p - goal_centre).norm() >= kGoalClearance;
      for (const auto& other : cans) fits = fits && (p - other).norm() >= kCanClearance;
      for (const auto& stash : stash_centres) fits = fits && (p - stash).norm() >= kStashClearance;
      for (const auto& post : posts) fits = fits && (p - post).norm() >= kCanClearance;
      if (!fits) continue;
      cans.push_back(p);
      builder.addMovable("can" + std::to_string(i + 2), can,
                         builder.poseOn("table", can, p.x(), p.y()));
      placed = true;
    }
    if (!placed)
      throw Error("scenario generator: could not place obstruction " + std::to_string(i + 1));
  }

  builder.setRobotInit(sceneRobotInit(
      start, Eigen::Vector3d(spec.robot_out_of_reach ? kOutOfReachBaseX : 0.0, 0.0, 0.0)));

  problem.scene = builder.build();
  problem.goal = {{"can1", "target"}};
  problem.description =
      std::to_string(spec.obstructions) + " obstruction(s)" +
      (spec.cardinal_posts ? ", putdown blocked by four posts at right angles" : "") +
      (spec.robot_out_of_reach ? ", robot out of reach" : "") + ", seed " +
      std::to_string(spec.seed);
  return problem;
}

namespace {

/// `layout: reach`: the table's legs and the target's distance ahead (GeneratorKeys).
void placeForReach(ConfigReader& reader, const GeneratorRobot& robot, double object_height,
                   GeneratorKeys& keys) {
  if (!robot.model) reader.failAt("layout", "the reach layout needs the run's robot model");
  const RobotState state = startState(robot.model, keys.start);
  std::vector<ArmReach> reaches;
  for (const ArmInfo& arm : robot.arms) reaches.push_back(armReach(state, arm));
  const PaperTableLayout table;
  // The top comes down to the lowest shoulder below it; otherwise the legs are the fixed
  // layout's to the bit (0.8 - 0.2 is not 0.6 in floating point).
  const double top = table.table_legs + table.table_thickness;
  double shoulder = top;
  for (const ArmReach& reach : reaches) shoulder = std::min(shoulder, reach.shoulder.z());
  keys.table_legs =
      shoulder < top ? std::max(kMinLegs, shoulder - table.table_thickness) : table.table_legs;
  const double grasp_height = keys.table_legs + table.table_thickness + object_height / 2;
  keys.target_x = reachAhead(reaches, grasp_height, kReachFraction);
  if (!(keys.target_x > 0.0))
    reader.failAt("layout", "the robot's arms do not reach a side grasp " +
                                std::to_string(grasp_height) + " m above the floor");
}

}  // namespace

GeneratorKeys readGeneratorKeys(ConfigReader& reader, const GeneratorRobot& robot,
                                double object_height) {
  GeneratorKeys keys;
  const std::string arm_state = reader.get<std::string>("arm_state", "");
  if (reader.has("arm_state") && arm_state.empty())
    reader.failAt("arm_state", "name a group_state every arm has, e.g. untucked");
  try {
    keys.start = robotStart(robot, arm_state);
  } catch (const ModelError& e) {
    reader.failAt("arm_state", e.what());
  }
  const std::string layout = reader.get<std::string>("layout", "fixed");
  if (layout == "reach") {
    placeForReach(reader, robot, object_height, keys);
  } else if (layout != "fixed") {
    reader.failAt("layout", "unknown layout '" + layout + "' (valid: fixed, reach)");
  }
  return keys;
}

namespace {

/// `number: N`, or `number: [N, ...]`: a mix, of which the seed picks one (training one
/// sampler on several scenarios; docs/learning.md, "One sampler for several scenarios").
int paperNumber(ConfigReader& reader, std::uint64_t seed) {
  if (!reader.has("number") || !reader.node()["number"].IsSequence())
    return static_cast<int>(reader.getInt("number", 1, 1, 5));
  const auto numbers = reader.get<std::vector<double>>("number", {});
  if (numbers.empty()) reader.failAt("number", "the list of scenarios to mix is empty");
  for (double n : numbers) {
    if (n != std::round(n) || n < 1 || n > 5)
      reader.failAt("number", "every scenario of the list must be 1, 2, 3, 4 or 5");
  }
  return static_cast<int>(numbers[Rng(seed).fork("scenario mix").index(numbers.size())]);
}

}  // namespace

ManipulationProblem problemFromConfig(const YAML::Node& node, const std::string& config_file,
                                      const std::string& config_dir, std::uint64_t run_seed,
                                      const GeneratorRobot& robot) {
  ConfigReader reader(node, config_file, "problem");
  if (reader.has("scene") == reader.has("scenario")) {
    reader.fail("give exactly one of 'scenario' (a generator) or 'scene' (a scene file)");
  }
  if (reader.has("base_motion")) {
    reader.failAt("base_motion",
                  "is no longer set by hand: the base moves when the robot has a base group "
                  "and something is out of reach from its start; remove the key");
  }
  if (reader.has("scene")) return sceneProblem(reader, config_dir);
  const std::string kind = reader.require<std::string>("scenario");
  const auto seed = reader.get<std::uint64_t>("seed", run_seed);
  ScenarioSpec spec;
  std::string out_of_reach_key;  // the key that asked for scenario 5's start
  if (kind == "paper") {
    spec = paperScenario(paperNumber(reader, seed), seed);
    out_of_reach_key = "number";
  } else if (kind == "obstructed_pick_place") {
    spec.seed = seed;
    spec.obstructions = static_cast<int>(reader.getInt("obstructions", 1, 0, 3));
    spec.cardinal_posts = reader.get<bool>("cardinal_posts", false);
    spec.robot_out_of_reach = reader.get<bool>("robot_out_of_reach", false);
    spec.ring_inner = reader.getPositive("ring_inner", spec.ring_inner);
    spec.ring_outer = reader.getPositive("ring_outer", spec.ring_outer);
    spec.post_offset = reader.getPositive("post_offset", spec.post_offset);
    spec.post_turn = reader.getPositive("post_turn", spec.post_turn, /*allow_zero=*/true);
    if (spec.post_turn > 45.0) reader.failAt("post_turn", "must be 0 to 45 degrees");
    out_of_reach_key = "robot_out_of_reach";
  } else {
    reader.failAt("scenario",
                  "unknown scenario '" + kind + "' (valid: paper, obstructed_pick_place)");
  }
  const GeneratorKeys keys = readGeneratorKeys(reader, robot, PaperTableLayout{}.can_height);
  spec.target_x = keys.target_x;
  spec.table_legs = keys.table_legs;
  if (spec.robot_out_of_reach && !keys.start.mobile_base) {
    reader.failAt(out_of_reach_key, "the robot starts out of reach of the table, but robot '" +
                                        robot.model->name() +
                                        "' has no base group to move it (a fixed-base robot)");
  }
  reader.finish();
  return generateScenario(spec, keys.start);
}

}  // namespace refinery
