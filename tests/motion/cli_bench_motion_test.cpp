// `refinery bench motion`: MotionBenchMaker's Panda problems (examples/motion/mbm_panda's
// sample, in MoveIt's formats) planned and re-checked in FCL, with the rows, the summary and
// the plot written; a folder with a scene but no request is bad input naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "robot/temp_files.h"
#include "run_command.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

fs::path sample() {
  return test::sourceDir() / "examples/motion/mbm_panda/sample";
}

std::string benchMotion(const fs::path& dir, const fs::path& out) {
  return "'" + test::cliPath().string() + "' bench motion '" + dir.string() + "' --robot '" +
         (test::sourceDir() / "examples/models/panda/panda.urdf").string() +
         "' --group arm --jobs 2 --quiet --out '" + out.string() + "'";
}

TEST(CliBenchMotion, PlansEveryProblemAndWritesRowsSummaryAndPlot) {
  test::TempDir dir;
  // Two families of the sample, two problems each: a folder of folders.
  for (const char* family : {"box_panda", "table_pick_panda"}) {
    fs::create_directories(dir.path() / "problems" / family);
    for (const char* file :
         {"scene0001.yaml", "request0001.yaml", "scene0002.yaml", "request0002.yaml"})
      fs::copy_file(sample() / family / file, dir.path() / "problems" / family / file);
  }
  const fs::path out = dir.path() / "out";
  const auto result = test::runCommand(benchMotion(dir.path() / "problems", out));
  ASSERT_EQ(result.exit_code, 0) << result.output;

  const auto lines = test::splitLines(test::readTextFile(out / "problems.csv"));
  ASSERT_EQ(lines.size(), 5u) << test::readTextFile(out / "problems.csv");
  EXPECT_EQ(lines[0],
            "problem,family,status,solved,time_s,simplified_time_s,path_length,states_checked,"
            "validated");
  EXPECT_EQ(lines[1].rfind("box_panda/0001,box_panda,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[4].rfind("table_pick_panda/0002,table_pick_panda,", 0), 0u) << lines[4];

  std::ifstream in(out / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in);
  const auto& families = summary["families"];
  ASSERT_EQ(families.size(), 3u);
  EXPECT_EQ(families[2]["family"], "all");
  EXPECT_EQ(families[2]["problems"], 4);
  std::size_t solved = 0;
  for (int f = 0; f < 2; ++f) solved += families[f]["solved"].get<std::size_t>();
  EXPECT_EQ(families[2]["solved"].get<std::size_t>(), solved);
  // Every solved row was re-checked in FCL (the default second plugin) and holds.
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].find(",solved,1,") != std::string::npos) {
      EXPECT_EQ(lines[i].back(), '1') << lines[i];
    }
  }
  EXPECT_GE(solved, 3u) << test::readTextFile(out / "summary.md");
  EXPECT_LE(families[2]["median_s"].get<double>(), families[2]["p95_s"].get<double>());
  EXPECT_LE(families[2]["p95_s"].get<double>(), families[2]["max_s"].get<double>());
  EXPECT_NE(test::readTextFile(out / "summary.md").find("| all | "), std::string::npos);
  const std::string svg = test::readTextFile(out / "times.svg");
  EXPECT_NE(svg.find("<polyline class=\"family\""), std::string::npos);
  EXPECT_NE(svg.find("box_panda ("), std::string::npos);
}

TEST(CliBenchMotion, ASceneWithoutItsRequestIsBadInputNamingIt) {
  test::TempDir dir;
  fs::copy_file(sample() / "box_panda/scene0001.yaml", dir.path() / "scene0007.yaml");
  const auto result = test::runCommand(benchMotion(dir.path(), dir.path() / "out"));
  EXPECT_EQ(result.exit_code, 2) << result.output;
  EXPECT_NE(result.output.find("scene0007.yaml: has no request0007.yaml beside it"),
            std::string::npos)
      << result.output;
}

}  // namespace
}  // namespace refinery
