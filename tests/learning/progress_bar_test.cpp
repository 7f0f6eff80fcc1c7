// The progress bar of long subcommands: redrawn in place on a terminal, plain and
// rate-limited lines otherwise.
#include <gtest/gtest.h>

#include <sstream>

#include "progress_bar.h"

namespace refinery::app {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ProgressBar, OnATerminalEveryUpdateRedrawsOneLine) {
  std::ostringstream out;
  ProgressBar bar(out, 4, /*interactive=*/true);
  for (int i = 0; i <= 4; ++i) bar.update(i, "mean reward " + std::to_string(i));
  bar.finish();
  const std::string text = out.str();
  EXPECT_EQ(count(text, "\r"), 5u);
  EXPECT_EQ(count(text, "\n"), 1u);  // only finish() ends the line
  EXPECT_NE(text.find("[############............] 2/4"), std::string::npos) << text;
  EXPECT_NE(text.find("mean reward 2"), std::string::npos);
  EXPECT_NE(text.find("ETA"), std::string::npos);
  EXPECT_NE(text.find("[########################] 4/4"), std::string::npos);
}

TEST(ProgressBar, OtherwisePlainLinesAtMostEveryFewSecondsAndTheLast) {
  std::ostringstream out;
  ProgressBar bar(out, 100, /*interactive=*/false);
  for (int i = 0; i <= 100; ++i) bar.update(i, "");
  bar.finish();
  const std::string text = out.str();
  EXPECT_EQ(count(text, "\r"), 0u);
  EXPECT_EQ(count(text, "\n"), 2u) << text;  // the first and the complete one (fast loop)
  EXPECT_NE(text.find("100/100"), std::string::npos);
}

TEST(ProgressBar, QuietPrintsNothing) {
  std::ostringstream out;
  ProgressBar bar(out, 3, true, /*quiet=*/true);
  bar.update(1, "x");
  bar.finish();
  EXPECT_TRUE(out.str().empty());
}

TEST(ProgressBar, FormatsSeconds) {
  EXPECT_EQ(ProgressBar::formatSeconds(0.84), "0.8s");
  EXPECT_EQ(ProgressBar::formatSeconds(42.4), "42s");
  EXPECT_EQ(ProgressBar::formatSeconds(65.0), "1m05s");
}

}  // namespace
}  // namespace refinery::app
