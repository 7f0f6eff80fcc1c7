// Collision checks per second: a robot against the paper's tabletop scene (table, three
// cans), through the "bullet" and "fcl" plugins as a run loads them. One check is
// setRobotState + inCollision() (no report, so a backend may stop at the first contact);
// forward kinematics is done beforehand and not timed.
//
// Robots: pr2_lite (boxes) and the real PR2 with its meshes as convex hulls
// ($REFINERY_SHARED_DATA/robots/pr2/pr2.urdf; skipped with a message when absent).
// States: "arm" = the scene's initial state with the right arm uniform in its limits (what a
// motion planner for that arm checks, mostly collision-free); "whole" = every joint uniform
// and the base anywhere near the table (mostly in collision, so early exits dominate).
// "hull24": the PR2's hulls simplified to at most 24 vertices; "trimesh": FCL with the
// meshes as triangle surfaces (mesh_as: mesh), the alternative to hulls.
//
// pandaCage: the Panda's arm uniform in its limits inside MotionBenchMaker's cage
// (examples/motion/mbm_panda/sample/cage_panda/scene0001.yaml), with forward kinematics
// timed too (setRobotState of a new arm state, as a motion planner asks): VAMP's
// spherized Panda in "spheres" and in "fcl", the mesh Panda in "fcl" and "bullet".
//
// pandaBatch: the same states, and the same in MotionBenchMaker's tall bookshelf, checked
// `batch` at a time with firstCollidingState (what the motion validator asks for the
// states of one motion): a check is a state whose verdict a call decided (the states up to
// and including the first colliding one), forward kinematics included. "free": only the
// states that collide with nothing, so that every state of every batch is checked.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "collision/plugin_worlds.h"
#include "refinery/moveit_yaml.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"

namespace {

using namespace refinery;

enum class Robot { Lite, Pr2 };
enum class States { Arm, Whole };

std::filesystem::path robotUrdf(Robot robot) {
  if (robot == Robot::Lite)
    return std::filesystem::path(REFINERY_SOURCE_DIR) / "examples/models/pr2_lite/pr2_lite.urdf";
  const char* shared = std::getenv("REFINERY_SHARED_DATA");
  if (shared == nullptr || *shared == '\0') return {};
  return std::filesystem::path(shared) / "robots/pr2/pr2.urdf";
}

std::vector<RobotState> makeStates(const std::shared_ptr<const RobotModel>& model,
                                   const Scene& scene, States kind, std::size_t count) {
  Rng rng(12345);
  RobotState initial(model);
  scene.applyRobotInit(initial);
  std::vector<RobotState> states;
  states.reserve(count);
  const JointGroup& arm = model->group("right_arm");
  for (std::size_t i = 0; i < count; ++i) {
    RobotState s = initial;
    if (kind == States::Whole) {
      s.setPositions(test::randomPositions(*model, rng));
    } else {
      Eigen::VectorXd q(static_cast<Eigen::Index>(arm.variables.size()));
      for (std::size_t k = 0; k < arm.variables.size(); ++k) {
        const auto& l = model->variableLimits()[static_cast<std::size_t>(arm.variables[k])];
        q[static_cast<Eigen::Index>(k)] = rng.uniform(l.lower, l.upper);
      }
      s.setGroupPositions(arm, q);
    }
    s.linkPoses();  // forward kinematics now, not in the timed loop
    states.push_back(std::move(s));
  }
  return states;
}

void collisionChecks(benchmark::State& bench, const std::string& plugin, Robot robot, States kind,
                     const std::string& settings = "{}") {
  const auto urdf = robotUrdf(robot);
  if (urdf.empty() || !std::filesystem::exists(urdf)) {
    bench.SkipWithError(robot == Robot::Pr2
                            ? "skipped: the real PR2 needs REFINERY_SHARED_DATA (../shared/data)"
                            : "skipped: examples/models/pr2_lite/pr2_lite.urdf is missing");
    return;
  }
  auto model = RobotModel::load(urdf);
  auto scene =
      Scene::load(std::filesystem::path(REFINERY_SOURCE_DIR) / "examples/scenes/paper_table.yaml");
  auto world = test::makePluginWorld(plugin, model, settings);
  const SceneState scene_state(scene);
  populateCollisionWorld(scene_state, *world);
  const std::vector<RobotState> states = makeStates(model, *scene, kind, 1024);

  std::size_t i = 0;
  std::int64_t colliding = 0;
  for (auto _ : bench) {
    world->setRobotState(states[i]);
    const bool hit = world->inCollision();
    benchmark::DoNotOptimize(hit);
    colliding += hit ? 1 : 0;
    i = (i + 1) % states.size();
  }
  bench.counters["checks_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
  bench.counters["colliding"] =
      benchmark::Counter(static_cast<double>(colliding) / static_cast<double>(bench.iterations()));
  bench.counters["links"] = static_cast<double>(model->links().size());
}

BENCHMARK_CAPTURE(collisionChecks, bullet_pr2lite_arm, "bullet", Robot::Lite, States::Arm);
BENCHMARK_CAPTURE(collisionChecks, fcl_pr2lite_arm, "fcl", Robot::Lite, States::Arm);
BENCHMARK_CAPTURE(collisionChecks, bullet_pr2lite_whole, "bullet", Robot::Lite, States::Whole);
BENCHMARK_CAPTURE(collisionChecks, fcl_pr2lite_whole, "fcl", Robot::Lite, States::Whole);
BENCHMARK_CAPTURE(collisionChecks, bullet_pr2_meshes_arm, "bullet", Robot::Pr2, States::Arm);
BENCHMARK_CAPTURE(collisionChecks, fcl_pr2_meshes_arm, "fcl", Robot::Pr2, States::Arm);
BENCHMARK_CAPTURE(collisionChecks, bullet_pr2_meshes_whole, "bullet", Robot::Pr2, States::Whole);
BENCHMARK_CAPTURE(collisionChecks, fcl_pr2_meshes_whole, "fcl", Robot::Pr2, States::Whole);
// Hulls simplified to at most 24 vertices (hull_max_vertices).
BENCHMARK_CAPTURE(collisionChecks, bullet_pr2_hull24_arm, "bullet", Robot::Pr2, States::Arm,
                  "{hull_max_vertices: 24}");
BENCHMARK_CAPTURE(collisionChecks, fcl_pr2_hull24_arm, "fcl", Robot::Pr2, States::Arm,
                  "{hull_max_vertices: 24}");
BENCHMARK_CAPTURE(collisionChecks, fcl_pr2_trimesh_arm, "fcl", Robot::Pr2, States::Arm,
                  "{mesh_as: mesh}");

void pandaCage(benchmark::State& bench, const std::string& plugin, const std::string& model_dir) {
  const std::filesystem::path examples = std::filesystem::path(REFINERY_SOURCE_DIR) / "examples";
  const bool spherized = model_dir == "panda_spherized";
  auto model = RobotModel::load(examples / "models" / model_dir /
                                (spherized ? "panda_spherized.urdf" : "panda.urdf"));
  const auto scene =
      loadMoveItScene(examples / "motion/mbm_panda/sample/cage_panda/scene0001.yaml", model.get());
  auto world = test::makePluginWorld(plugin, model);
  RobotState state(model);
  world->setRobotState(state);
  populateCollisionWorld(SceneState(scene.scene), *world);
  const JointGroup& arm = model->group(spherized ? "panda_arm" : "arm");
  Rng rng(12345);
  std::vector<Eigen::VectorXd> arms(
      1024, Eigen::VectorXd(static_cast<Eigen::Index>(arm.variables.size())));
  for (auto& q : arms) {
    for (std::size_t k = 0; k < arm.variables.size(); ++k) {
      const auto& l = model->variableLimits()[static_cast<std::size_t>(arm.variables[k])];
      q[static_cast<Eigen::Index>(k)] = rng.uniform(l.lower, l.upper);
    }
  }
  std::size_t i = 0;
  std::int64_t colliding = 0;
  for (auto _ : bench) {
    state.setGroupPositions(arm, arms[i]);
    world->setRobotState(state);
    const bool hit = world->inCollision();
    benchmark::DoNotOptimize(hit);
    colliding += hit ? 1 : 0;
    i = (i + 1) % arms.size();
  }
  bench.counters["checks_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
  bench.counters["colliding"] =
      benchmark::Counter(static_cast<double>(colliding) / static_cast<double>(bench.iterations()));
}

void pandaBatch(benchmark::State& bench, const std::string& plugin, const std::string& scene_dir,
                long batch, bool free_only) {
  const std::filesystem::path examples = std::filesystem::path(REFINERY_SOURCE_DIR) / "examples";
  auto model = RobotModel::load(examples / "models/panda_spherized/panda_spherized.urdf");
  const auto scene = loadMoveItScene(
      examples / "motion/mbm_panda/sample" / scene_dir / "scene0001.yaml", model.get());
  auto world = test::makePluginWorld(plugin, model);
  RobotState state(model);
  world->setRobotState(state);
  populateCollisionWorld(SceneState(scene.scene), *world);
  const JointGroup& arm = model->group("panda_arm");
  const auto dof = static_cast<Eigen::Index>(arm.variables.size());
  Rng rng(12345);
  std::vector<Eigen::VectorXd> arms;
  while (arms.size() < 1024) {
    Eigen::VectorXd q(dof);
    for (Eigen::Index k = 0; k < dof; ++k) {
      const auto& l = model->variableLimits()[static_cast<std::size_t>(arm.variables[k])];
      q[k] = rng.uniform(l.lower, l.upper);
    }
    state.setGroupPositions(arm, q);
    world->setRobotState(state);
    if (!free_only || !world->inCollision()) arms.push_back(q);
  }
  std::vector<Eigen::MatrixXd> batches;
  for (std::size_t first = 0; first + static_cast<std::size_t>(batch) <= arms.size();
       first += static_cast<std::size_t>(batch)) {
    Eigen::MatrixXd columns(dof, batch);
    for (long c = 0; c < batch; ++c) columns.col(c) = arms[first + static_cast<std::size_t>(c)];
    batches.push_back(columns);
  }
  std::size_t i = 0;
  std::int64_t decided = 0;
  for (auto _ : bench) {
    const long hit = world->firstCollidingState(state, arm.variables, batches[i]);
    benchmark::DoNotOptimize(hit);
    decided += hit < 0 ? batch : hit + 1;
    i = (i + 1) % batches.size();
  }
  bench.counters["checks_per_s"] =
      benchmark::Counter(static_cast<double>(decided), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(pandaBatch, spheres_cage_8, "spheres", "cage_panda", 8, false);
BENCHMARK_CAPTURE(pandaBatch, spheres_cage_free_16, "spheres", "cage_panda", 16, true);
BENCHMARK_CAPTURE(pandaBatch, spheres_bookshelf_8, "spheres", "bookshelf_tall_panda", 8, false);
BENCHMARK_CAPTURE(pandaBatch, spheres_bookshelf_free_16, "spheres", "bookshelf_tall_panda", 16,
                  true);
// 64 free states at once: what the final re-check of a free path segment asks (a segment
// of 0.64 rad at the planner's 0.01).
BENCHMARK_CAPTURE(pandaBatch, spheres_bookshelf_free_64, "spheres", "bookshelf_tall_panda", 64,
                  true);
BENCHMARK_CAPTURE(pandaBatch, fcl_bookshelf_8, "fcl", "bookshelf_tall_panda", 8, false);
BENCHMARK_CAPTURE(pandaBatch, fcl_bookshelf_free_16, "fcl", "bookshelf_tall_panda", 16, true);

BENCHMARK_CAPTURE(pandaCage, spheres_spherized, "spheres", "panda_spherized");
BENCHMARK_CAPTURE(pandaCage, fcl_spherized, "fcl", "panda_spherized");
BENCHMARK_CAPTURE(pandaCage, fcl_meshes, "fcl", "panda");
BENCHMARK_CAPTURE(pandaCage, bullet_meshes, "bullet", "panda");

}  // namespace
