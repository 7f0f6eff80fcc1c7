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
  std::string config;  ///< in examples/pick_place, or with "data/" in tests/reliability/data
  std::uint64_t seed;
};

fs::path configPath(const std::string& config) {
  if (config.rfind("data/", 0) == 0) return test::sourceDir() / "tests/reliability" / config;
  return test::sourceDir() / "examples/pick_place" / config;
}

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
  const fs::path config = configPath(c.config);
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
  const fs::path dir = test::scratchDir(
      "determinism", fs::path(c.config).filename().string() + "-" + std::to_string(c.seed));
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
// the blocked can that needs replanning, and scenario 5 with a collision-check budget that
// ends many of its searches (half of seed 1's 74 calls fail, many of them by max_checks):
// a search the budget ends must end alike every time.
INSTANTIATE_TEST_SUITE_P(
    Runs, Determinism,
    ::testing::Values(RunCase{"scenario1.yaml", 1}, RunCase{"scenario2.yaml", 3},
                      RunCase{"scenario1_randomized.yaml", 1},
                      RunCase{"scenario3_randomized.yaml", 2}, RunCase{"scenario2_uniform.yaml", 4},
                      RunCase{"scenario5_randomized.yaml", 2},  // the base moves
                      RunCase{"blocked_can.yaml", 3},           // replanning: 3 plans
                      RunCase{"data/scenario5_check_budget.yaml", 1},
                      RunCase{"data/scenario5_check_budget.yaml", 4}),
    [](const ::testing::TestParamInfo<RunCase>& info) {
      std::string name = fs::path(info.param.config).stem().string();
      return name + "_seed" + std::to_string(info.param.seed);
    });

}  // namespace
}  // namespace refinery
