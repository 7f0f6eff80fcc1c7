// clone() gives each thread its own world: clones used concurrently (sharing the immutable
// geometry) give the verdicts the original gives serially.
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "plugin_worlds.h"
#include "refinery/robot_state.h"
#include "refinery/scene.h"
#include "test_robots.h"

namespace refinery {
namespace {

class CollisionThreads : public ::testing::TestWithParam<std::string> {};

TEST_P(CollisionThreads, ClonesInParallelThreadsAgreeWithTheOriginal) {
  auto robot = RobotModel::load(test::pr2LiteUrdf());
  auto scene = Scene::load(test::sourceDir() / "examples/scenes/paper_table.yaml");
  auto world = test::makePluginWorld(GetParam(), robot);
  populateCollisionWorld(SceneState(scene), *world);
  Rng rng(99);
  std::vector<Eigen::VectorXd> samples;
  for (int i = 0; i < 400; ++i) samples.push_back(test::randomPositions(*robot, rng));

  std::vector<char> serial;
  RobotState state(robot);
  for (const auto& q : samples) {
    state.setPositions(q);
    world->setRobotState(state);
    serial.push_back(world->inCollision() ? 1 : 0);
  }
  const int threads = 2;
  std::vector<std::unique_ptr<CollisionWorld>> clones;
  for (int t = 0; t < threads; ++t) clones.push_back(world->clone());
  std::vector<std::vector<char>> results(threads);
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) {
    workers.emplace_back([&, t] {
      RobotState s(robot);
      // Each thread walks the samples in its own order so that the clones are in
      // different states at the same time.
      results[t].assign(samples.size(), 0);
      for (std::size_t k = 0; k < samples.size(); ++k) {
        const std::size_t i = t == 0 ? k : samples.size() - 1 - k;
        s.setPositions(samples[i]);
        clones[t]->setRobotState(s);
        results[t][i] = clones[t]->inCollision() ? 1 : 0;
      }
    });
  }
  for (auto& w : workers) w.join();
  for (int t = 0; t < threads; ++t) EXPECT_EQ(results[t], serial) << "thread " << t;
  EXPECT_GT(std::count(serial.begin(), serial.end(), 1), 0);
  EXPECT_GT(std::count(serial.begin(), serial.end(), 0), 0);
}

INSTANTIATE_TEST_SUITE_P(Plugins, CollisionThreads, ::testing::Values("bullet", "fcl"));

}  // namespace
}  // namespace refinery
