// `refinery run --json` writes each trajectory's time stamps and duration.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "run_command.h"
#include "test_support.h"

namespace refinery {
namespace {

namespace fs = std::filesystem;

TEST(CliRunTiming, TheJsonHasTimesAlignedWithTheWaypointsAndADuration) {
  const fs::path dir = test::scratchDir("timing_cli", "json");
  const fs::path out = dir / "out.json";
  const fs::path config = test::sourceDir() / "examples/pick_place/scenario1.yaml";
  const auto result = test::runCommand("'" + test::cliPath().string() + "' run '" +
                                       config.string() + "' --json '" + out.string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::ifstream in(out);
  const nlohmann::json json = nlohmann::json::parse(in);
  ASSERT_FALSE(json["trajectories"].empty());
  for (const auto& t : json["trajectories"]) {
    ASSERT_TRUE(t["times"].is_array()) << t;
    const auto times = t["times"].get<std::vector<double>>();
    ASSERT_EQ(times.size(), t["waypoints"].size()) << t;
    EXPECT_EQ(times.front(), 0.0) << "each piece's times start at 0";
    EXPECT_TRUE(std::is_sorted(times.begin(), times.end())) << t["times"];
    EXPECT_EQ(t["duration"].get<double>(), times.back());
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace refinery
