// --time-limit on pathological input: an unsolvable PDDL problem whose unsolvability the
// planner's heuristic cannot see, an object no arm can reach, a robot that starts in
// collision. With limits in the configs so generous that only --time-limit can end them,
// each command must return (ctest's TIMEOUT guards against a hang) with exit code 1 and a
// clear status (the robot in collision: said before planning). No wall-clock time is
// asserted.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "run_command.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

fs::path data(const std::string& name) {
  return test::sourceDir() / "tests/reliability/data" / name;
}

std::string cli(const std::string& arguments) {
  return "'" + test::cliPath().string() + "' " + arguments;
}

void expectCleanExit(const test::CommandResult& result, int code) {
  EXPECT_EQ(result.signal, 0) << result.output;
  EXPECT_EQ(result.exit_code, code) << result.output;
  for (const char* report : {"AddressSanitizer", "runtime error:", "internal error"})
    EXPECT_EQ(result.output.find(report), std::string::npos) << result.output;
}

/// `refinery run CONFIG --time-limit 2 --json`: exit 1, `status`, nothing solved.
void expectRunEndsWith(const std::string& config, const std::string& status) {
  const fs::path dir = test::scratchDir("deadline", config);
  const fs::path out = dir / "run.json";
  const auto result = test::runCommand(
      cli("run '" + data(config).string() + "' --time-limit 2 --json '" + out.string() + "'"));
  expectCleanExit(result, 1);
  EXPECT_NE(result.output.find("status: " + status), std::string::npos) << result.output;
  std::ifstream in(out);
  ASSERT_TRUE(in) << out;
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["solved"], false);
  EXPECT_EQ(json["status"], status);
  EXPECT_FALSE(json["message"].get<std::string>().empty());
  EXPECT_TRUE(json["trajectories"].empty());
  fs::remove_all(dir);
}

TEST(Deadlines, UnsolvablePddlProblemTimesOut) {
  const auto result =
      test::runCommand(cli("plan '" + data("switches_domain.pddl").string() + "' '" +
                           data("switches_problem.pddl").string() + "' --time-limit 2 --json"));
  expectCleanExit(result, 1);
  const auto brace = result.output.find('{');
  ASSERT_NE(brace, std::string::npos) << result.output;
  const nlohmann::json json = nlohmann::json::parse(result.output.substr(brace));
  EXPECT_EQ(json["status"], "timeout") << result.output;
  EXPECT_TRUE(json["plan"].empty()) << result.output;
}

TEST(Deadlines, ObjectNoArmCanReachFromAnywhereIsSaidAtOnceByName) {
  // Refinement could only resample until --time-limit; the domain checks reach first (the
  // time limit, 2 s, bounds how long that may take).
  const auto result = test::runCommand(
      cli("run '" + data("run_unreachable_can.yaml").string() + "' --time-limit 2"));
  expectCleanExit(result, 2);
  EXPECT_NE(result.output.find("run_unreachable_can.yaml:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("object 'can1' cannot be reached from anywhere"), std::string::npos)
      << result.output;
}

TEST(Deadlines, RobotInCollisionAtItsStartIsSaidAtOnce) {
  // Refinement could only resample until --time-limit; the session checks the start first.
  expectRunEndsWith("run_robot_in_collision.yaml", "start_in_collision");
}

}  // namespace
}  // namespace refinery
