// Training raises the reward on scenario 1 (Chitnis et al. 2016, Sec. V-B): the mean reward per
// reward event on fixed held-out problems, with the samplers at theta = 0 and then after
// `refinery train`'s loop (the example config's paper settings, N = 20, L = 16, ε = 4).
// Every seed is fixed, so the numbers are the same on every run.
#include <gtest/gtest.h>

#include <iostream>

#include "plugin_support.h"
#include "refinery/learning/trainer.h"
#include "refinery/pipeline.h"
#include "refinery/plugin_loader.h"
#include "test_support.h"

namespace refinery {
namespace {

TEST(TrainingImproves, MeanRewardOnHeldOutScenario1Problems) {
  RunConfig config =
      RunConfig::load(test::sourceDir() / "examples/pick_place/scenario1_learned.yaml",
                      /*weights_must_exist=*/false);
  config.weights.clear();  // start from theta = 0
  PluginLoader loader(test::buildTreePlugins());
  Pipeline session(config, loader);
  Trainer trainer(session);

  constexpr std::uint64_t kHeldOut = 9001;  // problems the training never sees
  constexpr int kProblems = 6;
  const double before = trainer.evaluate(kHeldOut, kProblems, Deadline::never());
  const TrainingResult result = trainer.train(1, Deadline::never());
  ASSERT_EQ(result.problems_done, 20);
  const double after = trainer.evaluate(kHeldOut, kProblems, Deadline::never());
  std::cout << "held-out mean reward per event: theta = 0: " << before << ", trained: " << after
            << "; mean episode reward, first quarter " << result.firstQuarterMeanReward()
            << ", last quarter " << result.lastQuarterMeanReward() << "\n";
  // Rewards lie in [-3, 5]: a gain of 1 per event is a large, not a marginal, improvement.
  EXPECT_GT(after, before + 1.0) << "before " << before << ", after " << after;
  EXPECT_GT(result.lastQuarterMeanReward(), result.firstQuarterMeanReward());
}

}  // namespace
}  // namespace refinery
