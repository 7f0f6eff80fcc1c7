// The training curves' arithmetic: moving averages over the last kCurveWindow episodes, the
// share of valid episodes, and the mean of trainings of different lengths.
#include <gtest/gtest.h>

#include "learning/training_curves.h"

namespace refinery::app {
namespace {

std::vector<EpisodeRecord> episodes(int n) {
  std::vector<EpisodeRecord> out;
  for (int i = 1; i <= n; ++i) {
    EpisodeRecord e;
    e.reward = i;
    e.mp_calls = static_cast<std::size_t>(2 * i);
    e.valid = i % 2 == 0;
    out.push_back(e);
  }
  return out;
}

TEST(TrainingCurves, MovingAveragesOverTheLastTenEpisodes) {
  ASSERT_EQ(kCurveWindow, 10);
  const TrainingCurves c = trainingCurves(episodes(20));
  ASSERT_EQ(c.reward.size(), 20u);
  EXPECT_DOUBLE_EQ(c.reward[0], 1.0);
  EXPECT_DOUBLE_EQ(c.reward[9], 5.5);    // mean of 1..10
  EXPECT_DOUBLE_EQ(c.reward[19], 15.5);  // mean of 11..20
  EXPECT_DOUBLE_EQ(c.mp_calls[19], 31.0);
  EXPECT_DOUBLE_EQ(c.solve_rate[0], 0.0);
  EXPECT_DOUBLE_EQ(c.solve_rate[1], 0.5);
  EXPECT_DOUBLE_EQ(c.solve_rate[19], 0.5);
}

TEST(TrainingCurves, TheMeanOfTrainingsUsesThoseThatHaveTheEpisode) {
  const TrainingCurves mean =
      meanCurves({trainingCurves(episodes(2)), trainingCurves(episodes(3))});
  ASSERT_EQ(mean.reward.size(), 3u);
  EXPECT_DOUBLE_EQ(mean.reward[1], 1.5);  // both: (1.5 + 1.5) / 2
  EXPECT_DOUBLE_EQ(mean.reward[2], 2.0);  // only the longer one
}

TEST(TrainingCurves, TheSvgHasThreePanelsPerRowAndALineEach) {
  const std::string svg =
      trainingCurvesSvg("t", {"scenario 1", "scenario 2"},
                        {{{"L", trainingCurves(episodes(5))}, {"LW", trainingCurves(episodes(5))}},
                         {{"L", trainingCurves(episodes(5))}}});
  std::size_t curves = 0;
  for (auto at = svg.find("class=\"curve\""); at != std::string::npos;
       at = svg.find("class=\"curve\"", at + 1))
    ++curves;
  EXPECT_EQ(curves, 3u * 3u);
  EXPECT_NE(svg.find("scenario 2: reward"), std::string::npos);
}

}  // namespace
}  // namespace refinery::app
