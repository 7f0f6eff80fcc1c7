#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "refinery/deadline.h"

namespace refinery {
namespace {

TEST(Deadline, NeverDoesNotExpire) {
  const Deadline d = Deadline::never();
  EXPECT_FALSE(d.expired());
  EXPECT_TRUE(d.isNever());
  EXPECT_TRUE(std::isinf(d.remainingSeconds()));
}

TEST(Deadline, NonPositiveOrInfiniteMeansNever) {
  EXPECT_TRUE(Deadline::in(0.0).isNever());
  EXPECT_TRUE(Deadline::in(-1.0).isNever());
  EXPECT_TRUE(Deadline::in(INFINITY).isNever());
  EXPECT_TRUE(Deadline::in(NAN).isNever());
}

TEST(Deadline, PastDeadlineIsExpired) {
  const Deadline d = Deadline::at(Deadline::Clock::now() - std::chrono::seconds(1));
  EXPECT_TRUE(d.expired());
  EXPECT_EQ(d.remainingSeconds(), 0.0);
}

TEST(Deadline, ExpiresAfterItsTime) {
  const Deadline d = Deadline::in(0.01);
  EXPECT_FALSE(d.isNever());
  EXPECT_LE(d.remainingSeconds(), 0.01);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_TRUE(d.expired());
}

TEST(Deadline, CappedTakesTheEarlier) {
  const Deadline far = Deadline::in(1000.0);
  EXPECT_LE(far.capped(1.0).remainingSeconds(), 1.0);
  const Deadline near = Deadline::in(1.0);
  EXPECT_EQ(near.capped(1000.0).when(), near.when());
  EXPECT_FALSE(Deadline::never().capped(5.0).isNever());
}

}  // namespace
}  // namespace refinery
