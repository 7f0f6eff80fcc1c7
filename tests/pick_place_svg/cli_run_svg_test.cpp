// `refinery run CONFIG --svg FILE` writes the picture of the run: it parses, names every
// body of the scenario, and has one tool-frame path per arm trajectory the JSON lists.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "manipulation/scenarios.h"
#include "run_command.h"
#include "svg_xml.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

std::string readFile(const fs::path& path) {
  return test::readTextFile(path);
}

fs::path scratch(const std::string& name) {
  return test::scratchDir("run-svg", name);
}

TEST(CliRunSvg, WritesThePictureOfTheRun) {
  const fs::path dir = scratch("scenario1");
  const fs::path svg = dir / "run.svg";
  const fs::path json = dir / "run.json";
  const fs::path config = test::sourceDir() / "examples/pick_place/scenario1.yaml";
  const auto r =
      test::runCommand(test::cliPath().string() + " run '" + config.string() + "' --svg '" +
                       svg.string() + "' --json '" + json.string() + "' --validate-with fcl");
  ASSERT_EQ(r.exit_code, 0) << r.output;  // scenario 1 solves with the config's seed
  ASSERT_TRUE(fs::exists(svg)) << r.output;
  const nlohmann::json run = nlohmann::json::parse(readFile(json));

  const std::string text = readFile(svg);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(text.c_str(), text.size()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  const auto* root = doc.RootElement();
  ASSERT_NE(root, nullptr);

  std::set<std::string> drawn;
  for (const auto* g : test::byTagAndClass(root, "g", "body"))
    drawn.insert(g->Attribute("data-name"));
  std::set<std::string> expected;
  const ManipulationProblem problem = generateScenario(paperScenario(1, 1));
  for (const auto& body : problem.scene->bodies()) expected.insert(body.name);
  EXPECT_EQ(drawn, expected);

  std::size_t arm_trajectories = 0;
  for (const auto& t : run["trajectories"]) arm_trajectories += t["group"] != "base" ? 1 : 0;
  EXPECT_EQ(test::byTagAndClass(root, "path", "ee-path").size(), arm_trajectories);
  if (run["solved"].get<bool>()) {
    EXPECT_GT(arm_trajectories, 0u);
    // Planned in bullet, re-checked in fcl: a disagreement fails the test.
    EXPECT_EQ(run["validated"], true) << run["validation"];
  }
  EXPECT_NE(test::textOf(root).find(run["status"].get<std::string>()), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace refinery
