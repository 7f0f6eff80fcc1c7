// `refinery run CONFIG --html FILE`: the page holds everything it needs (three.js, the
// viewer, the run's data) and its data agrees with the run's JSON — the scene's bodies, the
// trajectories' total duration, the plan steps in order, the goal object ending on its goal
// region. The browser tests (browser_replay_test.py) check what the page draws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pictures/replay/replay_geometry.h"
#include "replay_page_data.h"
#include "run_command.h"
#include "test_support.h"

namespace refinery::app {
namespace {

namespace fs = std::filesystem;

std::vector<float> floats(const std::string& base64) {
  static const std::string alphabet =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> bytes;
  unsigned buffer = 0;
  int bits = 0;
  for (const char c : base64) {
    if (c == '=') break;
    buffer = (buffer << 6) | static_cast<unsigned>(alphabet.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push_back(static_cast<unsigned char>((buffer >> bits) & 0xffu));
    }
  }
  std::vector<float> out(bytes.size() / sizeof(float));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
  return out;
}

TEST(ReplayGeometry, Base64IsTheStandardOne) {
  using detail::replay::base64;
  EXPECT_EQ(base64("", 0), "");
  EXPECT_EQ(base64("f", 1), "Zg==");
  EXPECT_EQ(base64("fo", 2), "Zm8=");
  EXPECT_EQ(base64("foobar", 6), "Zm9vYmFy");
}

TEST(ReplayPage, Scenario1HoldsTheRunAndEverythingItNeeds) {
  const fs::path dir = test::scratchDir("replay", "scenario1");
  const fs::path html = dir / "replay.html";
  const fs::path json = dir / "run.json";
  const fs::path config = test::sourceDir() / "examples/pick_place/scenario1.yaml";
  const auto r =
      test::runCommand(test::cliPath().string() + " run '" + config.string() + "' --html '" +
                       html.string() + "' --json '" + json.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string page = test::readTextFile(html);
  const nlohmann::json run = nlohmann::json::parse(test::readTextFile(json));

  // Self-contained: three.js and the viewer inside, nothing referred to.
  EXPECT_NE(page.find("REVISION=\"111\""), std::string::npos);
  EXPECT_NE(page.find("THREE.OrbitControls"), std::string::npos);
  EXPECT_NE(page.find("R.makePlayer = function"), std::string::npos);  // viewer/player.js
  EXPECT_EQ(page.find(" src="), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);

  const nlohmann::json data = test::replayPageData(page);
  ASSERT_FALSE(data.is_null());
  std::set<std::string> bodies;
  for (const auto& b : data["scene"]["bodies"]) bodies.insert(b["name"].get<std::string>());
  EXPECT_EQ(bodies, (std::set<std::string>{"table", "can1", "can2"})) << data["scene"].dump();
  EXPECT_FALSE(data["robot"]["links"].empty());

  // The frames span the trajectories, one after another, in plan order.
  double duration = 0.0;
  std::vector<std::string> actions;
  for (const auto& t : run["trajectories"]) {
    duration += t["duration"].get<double>();
    if (actions.empty() || actions.back() != t["action"]) actions.push_back(t["action"]);
  }
  const std::vector<float> times = floats(data["frames"]["times"]);
  ASSERT_EQ(times.size(), data["frames"]["count"].get<std::size_t>());
  for (std::size_t i = 1; i < times.size(); ++i) ASSERT_LE(times[i - 1], times[i]) << i;
  EXPECT_NEAR(times.back(), duration, 1e-3);
  ASSERT_EQ(data["steps"].size(), actions.size());
  for (std::size_t i = 0; i < actions.size(); ++i)
    EXPECT_EQ(data["steps"][i]["action"], actions[i]);
  const std::size_t links = data["robot"]["links"].size();
  EXPECT_EQ(floats(data["frames"]["link_poses"]).size(), times.size() * links * 7);

  // can1 ends on the red square (the region "target"), having started elsewhere.
  const auto& objects = data["frames"]["objects"];
  const std::vector<float> poses = floats(data["frames"]["object_poses"]);
  std::size_t can = 0;
  while (can < objects.size() && objects[can] != "can1") ++can;
  ASSERT_LT(can, objects.size());
  const auto at = [&](std::size_t frame) {
    const std::size_t o = (frame * objects.size() + can) * 7;
    return std::vector<double>{poses[o], poses[o + 1], poses[o + 2]};
  };
  nlohmann::json target;
  for (const auto& region : data["scene"]["regions"])
    if (region["name"] == "target") target = region;
  ASSERT_FALSE(target.is_null());
  const auto inTarget = [&](const std::vector<double>& p) {
    // The paper's target square is not turned: compare axis-aligned.
    return std::abs(p[0] - target["pose"][0].get<double>()) <=
               0.5 * target["size"][0].get<double>() &&
           std::abs(p[1] - target["pose"][1].get<double>()) <=
               0.5 * target["size"][1].get<double>();
  };
  EXPECT_FALSE(inTarget(at(0)));
  EXPECT_TRUE(inTarget(at(times.size() - 1)));

  // The final refinement's values: one per parameter that was sampled.
  std::size_t sampled = 0;
  for (const auto& [name, p] : run["parameters"].items()) sampled += p["fixed"].get<bool>() ? 0 : 1;
  EXPECT_EQ(data["samples"]["final"].size(), sampled);
}

// A run is reproducible from (config, seed), and so is its page: nothing in it depends on the
// clock (no wall or motion-planning times) or on addresses.
TEST(ReplayPage, SameConfigAndSeedGiveTheSamePage) {
  const fs::path dir = test::scratchDir("replay", "twice");
  const fs::path config = test::sourceDir() / "examples/pick_place/scenario1_learned.yaml";
  std::string pages[2];
  for (int i = 0; i < 2; ++i) {
    const fs::path html = dir / ("run" + std::to_string(i) + ".html");
    const auto r = test::runCommand(test::cliPath().string() + " run '" + config.string() +
                                    "' --html '" + html.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    pages[i] = test::readTextFile(html);
  }
  EXPECT_FALSE(pages[0].empty());
  EXPECT_TRUE(pages[0] == pages[1]);
  // The learned samplers' density is in it.
  EXPECT_FALSE(test::replayPageData(pages[0])["densities"].empty());
}

// The Panda's links have <visual> meshes: they are drawn from those, each mesh once, with
// every triangle's indices within its vertices.
TEST(ReplayPage, PandaIsDrawnFromItsVisualMeshes) {
  const fs::path dir = test::scratchDir("replay", "panda");
  const fs::path html = dir / "replay.html";
  const fs::path config = test::sourceDir() / "examples/pick_place/panda_tabletop.yaml";
  const auto r = test::runCommand(test::cliPath().string() + " run '" + config.string() +
                                  "' --html '" + html.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json data = test::replayPageData(test::readTextFile(html));
  ASSERT_FALSE(data.is_null());
  std::size_t visual = 0;
  for (const auto& link : data["robot"]["links"]) visual += link["visual"].get<bool>() ? 1 : 0;
  EXPECT_GE(visual, 8u);  // link0 .. link7 and the hand at least
  ASSERT_FALSE(data["meshes"].empty());
  for (const auto& mesh : data["meshes"]) {
    const std::vector<float> positions = floats(mesh["positions"]);
    const std::vector<float> raw = floats(mesh["indices"]);  // the bytes of uint32s
    std::vector<std::uint32_t> indices(raw.size());
    std::memcpy(indices.data(), raw.data(), raw.size() * sizeof(float));
    ASSERT_FALSE(positions.empty()) << mesh["source"];
    ASSERT_EQ(indices.size() % 3, 0u) << mesh["source"];
    for (const std::uint32_t i : indices) ASSERT_LT(i, positions.size() / 3) << mesh["source"];
  }
}

// `bench --html FILE --run SYSTEM/SCENARIO/ENV` writes the replay of that one run and benches
// nothing; a run the bench does not have is bad input that lists what it has.
TEST(ReplayPage, BenchReplaysTheChosenRun) {
  const fs::path dir = test::scratchDir("replay", "bench");
  const fs::path html = dir / "run.html";
  const std::string bench = test::cliPath().string() + " bench '" +
                            (test::sourceDir() / "examples/bench/table1.yaml").string() +
                            "' --quick --out '" + dir.string() + "'";
  const auto r = test::runCommand(bench + " --html '" + html.string() + "' --run B+R/2/1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "runs.jsonl")) << "benched anyway";
  const nlohmann::json data = test::replayPageData(test::readTextFile(html));
  ASSERT_FALSE(data.is_null());
  EXPECT_NE(data["subtitle"].get<std::string>().find("system B+R, scenario 2, environment 1"),
            std::string::npos)
      << data["subtitle"];
  EXPECT_GT(data["frames"]["count"].get<int>(), 1);

  const auto unknown = test::runCommand(bench + " --html '" + html.string() + "' --run Z/2/1");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("systems: B, L, U, B+R"), std::string::npos) << unknown.output;
  const auto beyond = test::runCommand(bench + " --html '" + html.string() + "' --run B/2/2");
  EXPECT_EQ(beyond.exit_code, 2) << beyond.output;  // --quick has environments 0 and 1
  const auto alone = test::runCommand(bench + " --html '" + html.string() + "'");
  EXPECT_EQ(alone.exit_code, 2) << alone.output;
}

TEST(ReplayPage, AFileThatCannotBeWrittenIsBadInput) {
  // Below a plain file no folder can be made, not even by root.
  const fs::path dir = test::scratchDir("replay", "unwritable");
  std::ofstream(dir / "plain") << "x";
  const fs::path html = dir / "plain" / "replay.html";
  const fs::path config = test::sourceDir() / "examples/pick_place/scenario1.yaml";
  const auto r = test::runCommand(test::cliPath().string() + " run '" + config.string() +
                                  "' --html '" + html.string() + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(html.string()), std::string::npos) << r.output;
}

}  // namespace
}  // namespace refinery::app
