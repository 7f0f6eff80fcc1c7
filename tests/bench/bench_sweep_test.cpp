// Sweeps: a system's `grid:` expands into one named system per combination, whose run
// config has the grid's values; a grid key the run config does not know is a located error.
#include <gtest/gtest.h>

#include <fstream>

#include "bench/bench_config.h"
#include "refinery/error.h"
#include "test_support.h"

namespace refinery::app {
namespace {

namespace fs = std::filesystem;

fs::path writeSweep(const fs::path& dir, const std::string& grid) {
  const fs::path file = dir / "sweep.yaml";
  std::ofstream(file)
      << "scenarios: [1]\nenvironments: 2\nsystems:\n"
      << "  - {name: B, config: \""
      << (test::sourceDir() / "examples/pick_place/scenario{N}.yaml").string() << "\"}\n"
      << "  - name: L\n    config: \""
      << (test::sourceDir() / "examples/pick_place/scenario{N}_learned.yaml").string()
      << "\"\n    train: true\n    grid:\n"
      << grid;
  return file;
}

TEST(BenchSweep, AGridIsOneNamedSystemPerCombinationWithItsValues) {
  const fs::path dir = test::scratchDir("bench-sweep", "grid");
  const BenchConfig config = BenchConfig::load(
      writeSweep(dir,
                 "      training.step_size: [0.01, 0.05]\n"
                 "      plugins.samplers.grasp_pose.features: [[target_distance, rbf], [rbf]]\n"));
  std::vector<std::string> names;
  for (const BenchSystem& system : config.systems) names.push_back(system.name);
  EXPECT_EQ(names, (std::vector<std::string>{"B", "L[step_size=0.01,features=target_distance+rbf]",
                                             "L[step_size=0.01,features=rbf]",
                                             "L[step_size=0.05,features=target_distance+rbf]",
                                             "L[step_size=0.05,features=rbf]"}));
  EXPECT_TRUE(config.systems[3].train);
  const RunConfig run = config.systemConfig(config.systems[3], 1);
  EXPECT_DOUBLE_EQ(run.training.step_size, 0.05);
  const YAML::Node features = run.samplers.at("grasp_pose").settings["features"];
  ASSERT_TRUE(features.IsSequence());
  EXPECT_EQ(features.size(), 2u);
  // The rest of the run config is the file's.
  EXPECT_EQ(run.training.problems, 20);
  EXPECT_EQ(config.systemConfig(config.systems[4], 1)
                .samplers.at("grasp_pose")
                .settings["features"]
                .size(),
            1u);
  EXPECT_EQ(config.systemConfig(config.systems[0], 1).samplers.at("grasp_pose").plugin, "baseline");
}

TEST(BenchSweep, ABadGridIsALocatedError) {
  const fs::path dir = test::scratchDir("bench-sweep", "bad");
  try {
    BenchConfig::load(writeSweep(dir, "      training.step_sise: [0.01]\n"));
    FAIL() << "an unknown grid key was accepted";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("sweep.yaml:9:"), std::string::npos) << message;
    EXPECT_NE(message.find("grid"), std::string::npos) << message;
    EXPECT_NE(message.find("step_sise"), std::string::npos) << message;
  }
  try {
    BenchConfig::load(writeSweep(dir, "      training.step_size: []\n"));
    FAIL() << "an empty list of values was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("non-empty list"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace refinery::app
