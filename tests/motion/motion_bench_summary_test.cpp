// The motion bench's summary (motion/motion_bench.h): solved counts per family and for all,
// and the median, mean, p95 and max over the solved problems only.
#include <gtest/gtest.h>

#include "motion/motion_bench.h"

namespace refinery {
namespace {

app::MotionBenchRow row(const std::string& family, bool solved, double time_s,
                        std::optional<bool> validated = std::nullopt) {
  app::MotionBenchRow r;
  r.family = family;
  r.problem = family + "/x";
  r.status = solved ? "solved" : "timeout";
  r.solved = solved && validated.value_or(true);
  r.time_s = time_s;
  r.validated = validated;
  return r;
}

TEST(MotionBenchSummary, CountsPerFamilyAndTakesTimesOverTheSolvedOnes) {
  std::vector<app::MotionBenchRow> rows;
  for (int i = 1; i <= 20; ++i) rows.push_back(row("a", true, 0.001 * i));  // 1..20 ms
  rows.push_back(row("a", false, 5.0));                      // a timeout: not in the times
  rows.push_back(row("b", true, 0.5, /*validated=*/false));  // found in collision
  rows.push_back(row("b", true, 0.1, true));
  const auto s = app::summarizeMotionBench(rows);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].family, "a");
  EXPECT_EQ(s[0].problems, 21u);
  EXPECT_EQ(s[0].solved, 20u);
  EXPECT_NEAR(*s[0].median_s, 0.0105, 1e-12);  // between the 10th and 11th
  EXPECT_NEAR(*s[0].mean_s, 0.0105, 1e-12);
  EXPECT_NEAR(*s[0].p95_s, 0.01905, 1e-12);  // 19 + 0.05 of the step to 20
  EXPECT_NEAR(*s[0].max_s, 0.020, 1e-12);
  EXPECT_EQ(s[1].solved, 1u);
  EXPECT_EQ(s[1].invalid, 1u);
  EXPECT_NEAR(*s[1].median_s, 0.1, 1e-12);
  EXPECT_EQ(s[2].family, "all");
  EXPECT_EQ(s[2].problems, 23u);
  EXPECT_EQ(s[2].solved, 21u);
  EXPECT_NEAR(*s[2].max_s, 0.1, 1e-12);
}

TEST(MotionBenchSummary, AFamilyWithoutASolutionHasNoTimes) {
  const auto s = app::summarizeMotionBench({row("a", false, 1.0)});
  EXPECT_EQ(s[0].solved, 0u);
  EXPECT_FALSE(s[0].median_s.has_value());
  EXPECT_NE(app::motionSummaryMarkdown(s, "about").find("| a | 0/1 | – |"), std::string::npos);
}

}  // namespace
}  // namespace refinery
