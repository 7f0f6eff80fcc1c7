#include "stack/stack_problem.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "manipulation/scenarios.h"
#include "manipulation/symbols.h"
#include "manipulation/world_sync.h"
#include "refinery/config.h"
#include "refinery/error.h"
#include "refinery/pddl/problem_builder.h"
#include "refinery/rng.h"

namespace refinery {

namespace {

// Blocks stand on the left of the paper's table, where the left arm reaches them from the start
// (world frame, metres); the spare spots, where a block in the way may be put, to the left.
constexpr double kBlockXMin = 0.70, kBlockXMax = 0.86;
constexpr double kBlockYMin = -0.12, kBlockYMax = 0.32;
constexpr double kBlockRadius = 0.04;
constexpr double kBlockHeight = 0.15;
constexpr double kBlockClearance = 0.18;  // between block centres
const Eigen::Vector2d kSpareCentres[] = {{0.76, 0.44}, {0.89, 0.40}};
constexpr double kSpareSize = 0.12;
// `layout: reach`: the blocks' area, as large as the fixed one but straight ahead of the
// robot, its far corners where the arms reach; a spare spot on either side of it, one for
// each arm of a two-armed robot, both within a one-armed robot's reach.
constexpr double kReachHalfDepth = 0.08, kReachHalfWidth = 0.22;
constexpr double kReachSpareY = 0.36;

/// Where the blocks and the spare spots go (world frame).
struct TowerArea {
  Eigen::Vector2d min, max;  ///< the blocks' centres
  std::vector<Eigen::Vector2d> spares;
  double table_x = 1.0;
};

TowerArea fixedArea() {
  return {{kBlockXMin, kBlockYMin}, {kBlockXMax, kBlockYMax}, {kSpareCentres[0], kSpareCentres[1]}};
}

/// The area whose far corners lie `reach` ahead of the robot's origin, the table centred on it.
TowerArea reachArea(double reach) {
  const double far = std::sqrt(std::max(0.0, reach * reach - kReachHalfWidth * kReachHalfWidth));
  const double centre = std::max(far - kReachHalfDepth, kReachHalfDepth);
  TowerArea area;
  area.min = {centre - kReachHalfDepth, -kReachHalfWidth};
  area.max = {centre + kReachHalfDepth, kReachHalfWidth};
  area.spares = {{centre, kReachSpareY}, {centre, -kReachSpareY}};
  area.table_x = centre;
  return area;
}

std::vector<std::pair<std::string, std::string>> towerOf(const std::vector<std::string>& blocks) {
  std::vector<std::pair<std::string, std::string>> on;
  for (std::size_t i = 0; i + 1 < blocks.size(); ++i) on.emplace_back(blocks[i], blocks[i + 1]);
  return on;
}

/// The goal agenda (pddl::Problem::goal_agenda): towers bottom up. First the placements
/// (a tower's bottom in its region), then each (on top below) at the height of `top` in its
/// goal tower: a block can only go onto one that is already where the goal wants it, and
/// putting one there earlier means taking it off again. None when a block starts on one the
/// goal puts above it (the Sussman anomaly: C on A, goal A on B on C): building bottom up
/// would then stack onto a block that still has to move, and take it all apart again.
void addTowerAgenda(const StackProblem& stack, const SceneState& initial,
                    pddl::ProblemBuilder& out) {
  using Stage = std::vector<std::pair<std::string, std::vector<std::string>>>;
  std::map<std::string, std::string> below_of;
  for (const auto& [top, below] : stack.on) below_of[top] = below;
  auto height = [&](std::string object) {
    std::size_t h = 0;  // the goal's towers have no cycles (checked when they are read)
    for (auto it = below_of.find(object); it != below_of.end() && h <= below_of.size();
         it = below_of.find(object), ++h)
      object = it->second;
    return h;
  };
  for (const auto& [top, below] : stack.on) {
    for (const std::string* object : {&top, &below}) {
      for (std::string support = detail::supportOf(initial, *object); !support.empty();
           support = detail::supportOf(initial, support))
        if (height(support) > height(*object)) return;  // only a tower's blocks are above 0
    }
  }
  std::vector<Stage> stages(1);
  for (const auto& placement : stack.base.goal)
    stages[0].push_back({"at", {placement.object, placement.region}});
  for (const auto& [top, below] : stack.on) {
    const std::size_t h = height(top);
    if (stages.size() <= h) stages.resize(h + 1);
    stages[h].push_back({"on", {top, below}});
  }
  for (const Stage& stage : stages)
    if (!stage.empty()) out.goalStage(stage);
}

void setGoalBodies(StackProblem& problem) {
  for (const auto& [top, below] : problem.on) {
    for (const auto* name : {&top, &below}) {
      auto& bodies = problem.base.goal_bodies;
      if (std::find(bodies.begin(), bodies.end(), *name) == bodies.end()) bodies.push_back(*name);
    }
  }
}

StackProblem sceneProblem(ConfigReader& reader, const std::string& config_dir) {
  StackProblem problem;
  problem.base.scene = loadSceneAt(reader, config_dir);
  problem.base.goal.clear();
  const Scene& scene = *problem.base.scene;
  const auto tower = reader.require<std::vector<std::string>>("tower");
  if (tower.size() < 2) reader.failAt("tower", "a tower needs at least two objects, top first");
  for (const auto& name : tower) {
    if (scene.bodyIndex(name) < 0 || scene.body(name).kind != BodyKind::Movable)
      reader.failAt("tower", "'" + name + "' is not a movable object of the scene");
    if (std::count(tower.begin(), tower.end(), name) > 1)
      reader.failAt("tower", "'" + name + "' is in the tower twice");
  }
  problem.on = towerOf(tower);
  if (reader.has("region")) {
    // The tower's bottom must end in this region (a Tower of Hanoi's last peg).
    const auto region = reader.require<std::string>("region");
    if (scene.findRegion(region) == nullptr)
      reader.failAt("region", "the scene has no region '" + region + "'");
    problem.base.goal.push_back({tower.back(), region});
  } else {
    reader.allow("region");
  }
  for (const auto& region : scene.regions()) {
    if (!problem.base.isGoalRegion(region.name)) problem.base.stash_regions.push_back(region.name);
  }
  problem.base.description = "scene " + scene.sourceFile().filename().string();
  return problem;
}

}  // namespace

StackProblem generateTower(int blocks, std::uint64_t seed, const GeneratorKeys& keys) {
  const TowerArea area = keys.target_x > 0.0 ? reachArea(keys.target_x) : fixedArea();
  PaperTableLayout layout;
  layout.table_x = area.table_x;
  layout.table_legs = keys.table_legs;
  Rng rng = Rng(seed).fork("tower");
  SceneBuilder builder;
  addPaperTable(builder, layout);
  const Shape block = Shape::cylinder(kBlockRadius, kBlockHeight);
  // Rejection sampling of the whole layout: a block that does not fit starts it over (one
  // at a time can paint itself into a corner).
  std::vector<Eigen::Vector2d> placed;
  for (int layout_try = 0; layout_try < 1000 && static_cast<int>(placed.size()) < blocks;
       ++layout_try) {
    placed.clear();
    for (int i = 0; i < blocks; ++i) {
      bool fits = false;
      Eigen::Vector2d p;
      for (int attempt = 0; attempt < 100 && !fits; ++attempt) {
        p = Eigen::Vector2d(rng.uniform(area.min.x(), area.max.x()),
                            rng.uniform(area.min.y(), area.max.y()));
        fits = std::all_of(placed.begin(), placed.end(), [&](const Eigen::Vector2d& q) {
          return (p - q).norm() >= kBlockClearance;
        });
      }
      if (!fits) break;
      placed.push_back(p);
    }
  }
  if (static_cast<int>(placed.size()) < blocks)
    throw Error("tower generator: could not place " + std::to_string(blocks) + " blocks");
  std::vector<std::string> names;
  for (int i = 0; i < blocks; ++i) {
    names.push_back("block" + std::to_string(i + 1));
    builder.addMovable(names.back(), block,
                       builder.poseOn("table", block, placed[i].x(), placed[i].y()));
  }
  StackProblem problem;
  for (std::size_t i = 0; i < area.spares.size(); ++i) {
    const std::string name = "spare" + std::to_string(i + 1);
    builder.addRegionOn(name, "table", area.spares[i].x(), area.spares[i].y(),
                        Eigen::Vector2d(kSpareSize, kSpareSize));
    problem.base.stash_regions.push_back(name);
  }
  builder.setRobotInit(sceneRobotInit(keys.start));
  problem.base.scene = builder.build();
  problem.base.goal.clear();
  problem.on = towerOf(names);
  problem.base.description =
      "tower of " + std::to_string(blocks) + " blocks, seed " + std::to_string(seed);
  setGoalBodies(problem);
  return problem;
}

StackProblem stackProblemFromConfig(const YAML::Node& node, const std::string& config_file,
                                    const std::string& config_dir, std::uint64_t run_seed,
                                    const GeneratorRobot& robot) {
  ConfigReader reader(node, config_file, "problem");
  if (reader.has("scene") == reader.has("scenario"))
    reader.fail("give exactly one of 'scenario' (a generator) or 'scene' (a scene file)");
  if (reader.has("scene")) {
    StackProblem problem = sceneProblem(reader, config_dir);
    reader.finish();
    setGoalBodies(problem);
    return problem;
  }
  const std::string kind = reader.require<std::string>("scenario");
  if (kind != "tower") reader.failAt("scenario", "unknown scenario '" + kind + "' (valid: tower)");
  const auto seed = reader.get<std::uint64_t>("seed", run_seed);
  const int blocks = static_cast<int>(reader.getInt("blocks", 3, 2, 4));
  const GeneratorKeys keys = readGeneratorKeys(reader, robot, kBlockHeight);
  reader.finish();
  return generateTower(blocks, seed, keys);
}

pddl::Problem stackPddlProblem(const StackProblem& stack, const std::vector<ArmInfo>& arms) {
  const ManipulationProblem& problem = stack.base;
  const Scene& scene = *problem.scene;
  const SceneState initial(problem.scene);
  ProblemPddlParts parts;
  parts.objects = scene.bodyNames(BodyKind::Movable);
  parts.locations = problem.locations();
  parts.putdown_targets = parts.objects;
  parts.putdown_targets.insert(parts.putdown_targets.end(), parts.locations.begin(),
                               parts.locations.end());

  pddl::ProblemBuilder out("stack", "stack", "generated problem (" + problem.description + ")");
  addProblemObjects(out, problem, arms, parts);
  addReachFacts(out, problem, arms, parts);
  addInitialPlacements(out, problem, parts);
  std::vector<std::string> covered;  // objects something stands on
  for (const auto& object : parts.objects) {
    const std::string below = detail::supportOf(initial, object);
    if (!below.empty()) {
      out.fact("on", {object, below});
      covered.push_back(below);
    }
  }
  for (const auto& object : parts.objects) {
    if (std::find(covered.begin(), covered.end(), object) == covered.end())
      out.fact("clear", {object});
  }
  if (!problem.fixed_base) {
    // How each tower is reached (stack.pddl's above): as its bottom object, where that
    // stands, and as the location it stands in, if any.
    const std::map<std::string, std::string> location_of = initialPlacements(problem, parts);
    for (const auto& object : parts.objects) {
      std::string bottom = object;
      for (std::string below; !(below = detail::supportOf(initial, bottom)).empty();)
        bottom = below;
      if (bottom != object) out.fact("above", {object, bottom});
      const auto it = location_of.find(bottom);
      if (it != location_of.end()) out.fact("above", {object, it->second});
    }
  }
  // Hanoi's rule, from the shapes: nothing goes onto an object narrower than itself.
  for (const auto& top : parts.objects) {
    for (const auto& below : parts.objects) {
      if (top != below &&
          horizontalRadius(scene.body(top)) <= horizontalRadius(scene.body(below)) + 1e-3)
        out.fact("fits-on", {top, below});
    }
  }
  for (const auto& [top, below] : stack.on) out.goal("on", {top, below});
  for (const auto& placement : problem.goal) out.goal("at", {placement.object, placement.region});
  addTowerAgenda(stack, initial, out);
  return out.problem();
}

}  // namespace refinery
