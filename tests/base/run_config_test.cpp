#include <gtest/gtest.h>

#include <fstream>

#include "refinery/default_config.h"
#include "refinery/error.h"
#include "refinery/run_config.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

class RunConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("refinery_run_config_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "configs");
    fs::create_directories(dir_ / "models");
    std::ofstream(dir_ / "models" / "robot.urdf") << "<robot name='r'/>";
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& text) {
    const fs::path file = dir_ / "configs" / "run.yaml";
    std::ofstream(file) << text;
    return file;
  }
  std::string errorOf(const std::string& text) {
    try {
      RunConfig::load(write(text));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(RunConfigTest, ReadsEverySectionAndResolvesPathsAgainstTheFile) {
  const RunConfig config = RunConfig::load(write(
      "robot: ../models/robot.urdf\n"
      "seed: 42\n"
      "plugin_paths: [../plugins]\n"
      "plugins:\n"
      "  task_planner: {plugin: ff}\n"
      "  samplers:\n"
      "    grasp_pose: {plugin: uniform}\n"
      "    base_pose: {plugin: baseline, extra: 1}\n"
      "refinement: {algorithm: backtracking, max_iterations: 7, max_replans: 2,"
      " return_after_repeats: 12, raise: most_frequent}\n"
      "training: {problems: 3, samples_per_problem: 9, episode_length: 2, step_size: 0.5}\n"));
  EXPECT_EQ(config.robot, (dir_ / "models" / "robot.urdf").lexically_normal());
  EXPECT_EQ(config.seed, 42U);
  ASSERT_EQ(config.plugin_paths.size(), 1U);
  EXPECT_EQ(config.plugin_paths[0], (dir_ / "plugins").lexically_normal());
  EXPECT_EQ(config.task_planner.plugin, "ff");
  EXPECT_EQ(config.task_planner.key_path, "plugins.task_planner");
  // What the config leaves out comes from the default config (examples/defaults.yaml).
  EXPECT_EQ(config.motion_planner.plugin, defaultPlugin("motion_planner"));
  EXPECT_EQ(config.motion_planner.key_path, "plugins.motion_planner");
  EXPECT_EQ(config.domain.plugin, defaultPlugin("domain"));
  ASSERT_EQ(config.samplers.size(), 2U);
  EXPECT_EQ(config.samplers.at("base_pose").settings["extra"].as<int>(), 1);
  EXPECT_EQ(config.refinement.algorithm, "backtracking");
  EXPECT_EQ(config.refinement.max_iterations, 7);
  EXPECT_EQ(config.refinement.return_after_repeats, 12);
  EXPECT_EQ(config.refinement.raise, "most_frequent");
  EXPECT_EQ(config.training.samples_per_problem, 9);
  EXPECT_EQ(config.pluginSpecs().size(), 6U);  // domain, three planners and worlds, two samplers
  EXPECT_EQ(config.contextFor(config.task_planner).config_dir, dir_ / "configs");
}

TEST_F(RunConfigTest, MissingFileNamesTheKey) {
  const std::string message = errorOf("robot: ../models/nope.urdf\n");
  EXPECT_NE(message.find("run.yaml:1:8: robot: file not found"), std::string::npos) << message;
}

TEST_F(RunConfigTest, UnknownKeysAtEveryLevel) {
  EXPECT_NE(errorOf("robots: x\n").find("unknown key 'robots'"), std::string::npos);
  EXPECT_NE(errorOf("plugins: {planner: {plugin: ff}}\n").find("plugins: unknown key 'planner'"),
            std::string::npos);
  EXPECT_NE(errorOf("refinement: {iterations: 3}\n").find("refinement: unknown key 'iterations'"),
            std::string::npos);
}

TEST_F(RunConfigTest, PluginEntryNeedsItsPluginName) {
  const std::string message = errorOf("plugins:\n  collision_world: {margin: 1}\n");
  EXPECT_NE(message.find("plugins.collision_world: missing required key 'plugin'"),
            std::string::npos)
      << message;
}

TEST_F(RunConfigTest, TheProblemIsTheDomainsToRead) {
  // Its keys are checked by the domain (scenarios_test.cpp); the config only wants a mapping.
  EXPECT_NE(errorOf("problem: [1, 2]\n").find("problem: expected a mapping"), std::string::npos);
}

TEST_F(RunConfigTest, TheOldDomainFileFormIsRefusedWithTheNewOne) {
  const std::string message = errorOf("domain: ../domains/pick_place.pddl\n");
  EXPECT_NE(message.find("{plugin: pick_place}"), std::string::npos) << message;
}

TEST_F(RunConfigTest, ARobotThatIsAFolderIsRefused) {
  fs::create_directories(dir_ / "configs" / "folder");
  const std::string message = errorOf("robot: folder\n");
  EXPECT_NE(message.find("robot: not a file"), std::string::npos) << message;
}

TEST_F(RunConfigTest, TheSrdfMayBeNamedAndMustBeAFile) {
  std::ofstream(dir_ / "models" / "mine.srdf") << "<robot name='r'/>";
  const RunConfig config =
      RunConfig::load(write("robot: ../models/robot.urdf\nsrdf: ../models/mine.srdf\n"));
  EXPECT_EQ(config.srdf, (dir_ / "models" / "mine.srdf").lexically_normal());
  EXPECT_TRUE(RunConfig::load(write("robot: ../models/robot.urdf\n")).srdf.empty());
  const std::string message = errorOf("robot: ../models/robot.urdf\nsrdf: ../models/no.srdf\n");
  EXPECT_NE(message.find("run.yaml:2:7: srdf: file not found"), std::string::npos) << message;
}

TEST_F(RunConfigTest, EmptyFileIsAnError) {
  EXPECT_NE(errorOf("").find("the config is empty"), std::string::npos);
}

TEST_F(RunConfigTest, BadValues) {
  EXPECT_NE(errorOf("refinement: {algorithm: greedy}\n").find("unknown value 'greedy'"),
            std::string::npos);
  EXPECT_NE(errorOf("training: {step_size: 0}\n").find("must be a finite number > 0"),
            std::string::npos);
  EXPECT_NE(errorOf("refinement: {raise: first}\n").find("unknown value 'first'"),
            std::string::npos);
  const std::string repeats = errorOf("refinement: {return_after_repeats: -1}\n");
  EXPECT_NE(repeats.find("refinement.return_after_repeats"), std::string::npos) << repeats;
  EXPECT_NE(errorOf("seed: -3\n").find("seed: expected a non-negative integer"), std::string::npos);
}

}  // namespace
}  // namespace refinery
