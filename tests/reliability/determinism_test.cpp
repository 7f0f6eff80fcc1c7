// The same config and seed give the same run: `refinery run --json` twice, with both
// refiners and several scenarios, must agree on everything but the clock (symbolic plans,
// parameter values, trajectories, counts, status). Each run's final trajectories are also
// re-validated in the other collision plugin (--validate-with fcl; the configs plan in
// bullet).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_command.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

struct RunCase {
  std::string config;  ///< in examples/pick_place
  std::uint64_t seed;
};

void PrintTo(const RunCase& c, std::ostream* os) {
  *os << c.config << " seed " << c.seed;
}

/// The run without what depends on the clock: every key ending in "time_s".
nlohmann::json withoutTimes(const nlohmann::json& j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, value] : j.items()) {
      const bool timing = key.size() >= 6 && key.compare(key.size() - 6, 6, "time_s") == 0;
      if (!timing) out[key] = withoutTimes(value);
    }
    return out;
  }
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& item : j) out.push_back(withoutTimes(item));
    return out;
  }
  return j;
}

nlohmann::json runOnce(const RunCase& c, const fs::path& out) {
  const fs::path config = test::sourceDir() / "examples/pick_place" / c.config;
  const auto result = test::runCommand("'" + test::cliPath().string() + "' run '" +
                                       config.string() + "' --seed " + std::to_string(c.seed) +
                                       " --validate-with fcl --json '" + out.string() + "'");
  EXPECT_EQ(result.signal, 0) << result.output;
  EXPECT_TRUE(result.exit_code == 0 || result.exit_code == 1) << result.output;
  std::ifstream in(out);
  EXPECT_TRUE(in) << out << "\n" << result.output;
  if (!in) return {};
  return nlohmann::json::parse(in);
}

class Determinism : public ::testing::TestWithParam<RunCase> {};

TEST_P(Determinism, SameConfigAndSeedGiveTheSameRun) {
  const RunCase& c = GetParam();
  const fs::path dir = test::scratchDir("determinism", c.config + "-" + std::to_string(c.seed));
  const nlohmann::json first = runOnce(c, dir / "first.json");
  const nlohmann::json second = runOnce(c, dir / "second.json");
  ASSERT_FALSE(first.empty());
  ASSERT_FALSE(second.empty());
  EXPECT_EQ(first["seed"], c.seed);
  // Something was actually decided: a plan and sampled parameter values.
  EXPECT_FALSE(first["plan"].empty()) << first.dump(1);
  EXPECT_FALSE(first["parameters"].empty()) << first.dump(1);
  EXPECT_GE(first["final_refinement"]["samples"].get<int>(), 1);

  const nlohmann::json a = withoutTimes(first);
  const nlohmann::json b = withoutTimes(second);
  for (const auto& [key, value] : a.items()) {
    EXPECT_EQ(value, b[key]) << "key '" << key << "' differs between two runs";
  }
  EXPECT_EQ(a, b);
  if (first["solved"].get<bool>()) {
    EXPECT_EQ(first["validated"], true) << first["validation"];
  }
  fs::remove_all(dir);
}

// Backtracking (the hand-coded samplers, B) and randomized refinement (baseline and uniform
// samplers), over scenarios with one to three obstructions, one where the base must move,
// and the blocked can that needs replanning.
INSTANTIATE_TEST_SUITE_P(
    Runs, Determinism,
    ::testing::Values(RunCase{"scenario1.yaml", 1}, RunCase{"scenario2.yaml", 3},
                      RunCase{"scenario1_randomized.yaml", 1},
                      RunCase{"scenario3_randomized.yaml", 2}, RunCase{"scenario2_uniform.yaml", 4},
                      RunCase{"scenario5_randomized.yaml", 2},  // the base moves
                      RunCase{"blocked_can.yaml", 3}),          // replanning: 3 plans
    [](const ::testing::TestParamInfo<RunCase>& info) {
      std::string name = info.param.config.substr(0, info.param.config.find('.'));
      return name + "_seed" + std::to_string(info.param.seed);
    });

}  // namespace
}  // namespace refinery
