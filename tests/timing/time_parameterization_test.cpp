// TimedPath (rest-at-corners time-optimal timing) and checkTiming, its independent checker.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "refinery/time_parameterization.h"

namespace refinery {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

using Path = std::vector<Eigen::VectorXd>;

MotionLimits limits(std::vector<double> v, std::vector<double> a, std::vector<bool> wraps = {}) {
  MotionLimits l;
  if (wraps.empty()) wraps.assign(v.size(), false);
  for (std::size_t j = 0; j < v.size(); ++j) l.names.push_back("j" + std::to_string(j));
  l.max_velocity = std::move(v);
  l.max_acceleration = std::move(a);
  l.wraps = std::move(wraps);
  return l;
}

Eigen::VectorXd q(std::initializer_list<double> values) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (double v : values) out[i++] = v;
  return out;
}

std::vector<double> scaled(std::vector<double> times, double factor) {
  for (double& t : times) t *= factor;
  return times;
}

/// Paths with corners, a dense straight line, and limits where one joint's velocity and
/// another's acceleration bind.
struct Case {
  const char* name;
  Path path;
  MotionLimits limits;
};

std::vector<Case> cases() {
  Path dense;
  for (int i = 0; i <= 20; ++i) dense.push_back(q({0.1 * i, -0.05 * i, 0.02 * i}));
  return {
      {"trapezoid", {q({0.0}), q({3.0})}, limits({1.0}, {2.0})},
      {"triangle", {q({0.0}), q({0.1})}, limits({1.0}, {2.0})},
      {"corners",
       {q({0, 0, 0}), q({1.0, 0.5, -0.2}), q({1.2, -0.3, 0.4}), q({0.2, 0.1, 0.0})},
       limits({1.0, 0.6, 2.0}, {1.5, 0.5, 3.0})},
      {"dense_straight", dense, limits({0.8, 0.3, 1.0}, {1.0, 2.0, 0.5})},
      // Joint 0's velocity and joint 1's acceleration bind: 10% faster still satisfies
      // each joint on its own, only the straight-line check sees it.
      {"mixed_binding", {q({0, 0}), q({40.0, 40.0})}, limits({1.0, 100.0}, {100.0, 0.1})},
      {"infinite_velocity",
       {q({0, 0}), q({1.0, 0.5}), q({0.0, 2.0})},
       limits({kInf, kInf}, {2.0, 1.0})},
  };
}

TEST(RestToRestTime, IsTheTrapezoidOrTheTriangle) {
  EXPECT_DOUBLE_EQ(restToRestTime(3.0, 1.0, 2.0), 3.0 / 1.0 + 1.0 / 2.0);
  EXPECT_DOUBLE_EQ(restToRestTime(0.1, 1.0, 2.0), 2.0 * std::sqrt(0.1 / 2.0));
  // At L = v²/a both agree.
  EXPECT_DOUBLE_EQ(restToRestTime(0.5, 1.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(restToRestTime(4.0, kInf, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(restToRestTime(0.0, 1.0, 1.0), 0.0);
}

TEST(TimedPath, OneSegmentTakesTheClosedFormTime) {
  EXPECT_DOUBLE_EQ(TimedPath({q({0.0}), q({3.0})}, limits({1.0}, {2.0})).duration(), 3.5);
  EXPECT_NEAR(TimedPath({q({0.0}), q({0.1})}, limits({1.0}, {2.0})).duration(),
              2.0 * std::sqrt(0.05), 1e-12);
  // Two joints move together: joint 1 covers 2 at 0.5 rad/s at most, so it binds.
  EXPECT_NEAR(TimedPath({q({0, 0}), q({1.0, 2.0})}, limits({1.0, 0.5}, {10.0, 10.0})).duration(),
              restToRestTime(2.0, 0.5, 10.0), 1e-12);
}

TEST(TimedPath, TimesStartAtZeroAndIncrease) {
  for (const Case& c : cases()) {
    const TimedPath timed(c.path, c.limits);
    const auto& t = timed.times();
    ASSERT_EQ(t.size(), c.path.size()) << c.name;
    EXPECT_EQ(t.front(), 0.0) << c.name;
    for (std::size_t i = 1; i < t.size(); ++i) EXPECT_GT(t[i], t[i - 1]) << c.name << " " << i;
    EXPECT_DOUBLE_EQ(timed.duration(), t.back()) << c.name;
  }
}

TEST(TimedPath, DenseSamplesStayWithinTheLimitsAndPassThroughTheWaypoints) {
  for (const Case& c : cases()) {
    const TimedPath timed(c.path, c.limits);
    for (std::size_t i = 0; i < c.path.size(); ++i)
      EXPECT_TRUE(timed.sample(timed.times()[i]).position.isApprox(c.path[i], 1e-9))
          << c.name << " waypoint " << i;
    const double dt = timed.duration() / 2000.0;
    PathSample previous = timed.sample(0.0);
    for (int k = 1; k <= 2000; ++k) {
      const PathSample s = timed.sample(k * dt);
      for (std::size_t j = 0; j < c.limits.size(); ++j) {
        const auto jj = static_cast<Eigen::Index>(j);
        EXPECT_LE(std::abs(s.velocity[jj]), c.limits.max_velocity[j] * (1 + 1e-9)) << c.name;
        EXPECT_LE(std::abs(s.acceleration[jj]), c.limits.max_acceleration[j] * (1 + 1e-9))
            << c.name;
        // The positions agree with the velocities (finite differences stay within limits).
        const double moved = std::abs(s.position[jj] - previous.position[jj]) / dt;
        EXPECT_LE(moved, c.limits.max_velocity[j] * (1 + 1e-6) + 1e-9) << c.name << " k " << k;
      }
      previous = s;
    }
  }
}

TEST(TimedPath, RestsAtTheEndsAndAtCornersButNotOnStraightLines) {
  const Case corners = cases()[2];
  const TimedPath timed(corners.path, corners.limits);
  for (double t : timed.times()) EXPECT_LT(timed.sample(t).velocity.norm(), 1e-9) << t;
  EXPECT_GT(timed.sample(0.5 * timed.times()[1]).velocity.norm(), 0.0);

  const Case dense = cases()[3];
  const TimedPath line(dense.path, dense.limits);
  const TimedPath two({dense.path.front(), dense.path.back()}, dense.limits);
  // Collinear waypoints are merged: 20 segments take as long as one.
  EXPECT_NEAR(line.duration(), two.duration(), 1e-9);
  EXPECT_GT(line.sample(line.times()[10]).velocity.norm(), 0.1);
  EXPECT_LT(line.sample(0.0).velocity.norm(), 1e-12);
  EXPECT_LT(line.sample(line.duration()).velocity.norm(), 1e-12);
}

TEST(TimedPath, ZeroLengthSegmentsAndSingleWaypoints) {
  const MotionLimits l = limits({1.0, 1.0}, {1.0, 1.0});
  const TimedPath repeated({q({0, 0}), q({0, 0}), q({1, 0}), q({1, 0}), q({1, 1})}, l);
  const auto& t = repeated.times();
  EXPECT_EQ(t[1], 0.0);
  EXPECT_GT(t[2], 0.0);
  EXPECT_EQ(t[3], t[2]);
  EXPECT_NEAR(t[4], 2.0 * restToRestTime(1.0, 1.0, 1.0), 1e-12);
  EXPECT_FALSE(checkTiming({q({0, 0}), q({0, 0}), q({1, 0}), q({1, 0}), q({1, 1})}, t, l));

  const TimedPath still({q({0.3, 0.4}), q({0.3, 0.4})}, l);
  EXPECT_EQ(still.times(), (std::vector<double>{0.0, 0.0}));
  EXPECT_TRUE(still.sample(1.0).position.isApprox(q({0.3, 0.4})));

  const TimedPath one({q({0.3, 0.4})}, l);
  EXPECT_EQ(one.times(), std::vector<double>{0.0});
  EXPECT_EQ(one.duration(), 0.0);
  EXPECT_TRUE(one.sample(2.0).position.isApprox(q({0.3, 0.4})));
  EXPECT_TRUE(one.sample(2.0).velocity.isZero());
  EXPECT_TRUE(TimedPath({}, l).times().empty());
  EXPECT_THROW(TimedPath({q({1.0})}, l), std::invalid_argument);
  EXPECT_THROW(TimedPath({q({1.0})}, limits({0.0}, {1.0})), std::invalid_argument);
  EXPECT_THROW(TimedPath({q({1.0})}, limits({1.0}, {kInf})), std::invalid_argument);
}

TEST(TimedPath, ContinuousJointsTurnTheShortWayAsOmplDoes) {
  const MotionLimits wraps = limits({1.0}, {1.0}, {true});
  const Path path{q({3.0}), q({-3.0})};
  const TimedPath timed(path, wraps);
  const double shortest = 2.0 * kPi - 6.0;
  EXPECT_NEAR(timed.duration(), restToRestTime(shortest, 1.0, 1.0), 1e-12);
  for (int k = 0; k <= 100; ++k) {
    const PathSample s = timed.sample(timed.duration() * k / 100.0);
    // Through pi (3.0 up to 2 pi - 3.0), not through 0.
    EXPECT_GE(s.position[0], 3.0 - 1e-12);
    EXPECT_LE(s.position[0], 2.0 * kPi - 3.0 + 1e-12);
    EXPECT_GE(s.velocity[0], 0.0);
  }
  EXPECT_NEAR(pathDifference(q({3.0}), q({-3.0}), {true})[0], shortest, 1e-12);
  EXPECT_NEAR(pathDifference(q({3.0}), q({-3.0}), {false})[0], -6.0, 1e-12);
  EXPECT_FALSE(checkTiming(path, timed.times(), wraps));
  // Read as a joint that does not wrap, the same times sweep 6 rad far too fast.
  EXPECT_TRUE(checkTiming(path, timed.times(), limits({1.0}, {1.0}, {false})));
}

TEST(CheckTiming, AcceptsTimedPathsAndSlowerOnesAndCatchesTenPercentFaster) {
  for (const Case& c : cases()) {
    const TimedPath timed(c.path, c.limits);
    const auto violation = checkTiming(c.path, timed.times(), c.limits);
    EXPECT_FALSE(violation) << c.name << ": " << violation->what;
    EXPECT_FALSE(checkTiming(c.path, scaled(timed.times(), 1.1), c.limits)) << c.name;
    const auto fast = checkTiming(c.path, scaled(timed.times(), 0.9), c.limits);
    ASSERT_TRUE(fast) << c.name;
    EXPECT_GE(fast->variable, 0) << c.name;
    EXPECT_NE(fast->what.find("j"), std::string::npos) << fast->what;
  }
}

TEST(CheckTiming, NamesTheJointWhoseVelocityLimitASegmentExceeds) {
  const Case dense = cases()[3];
  const TimedPath line(dense.path, dense.limits);
  std::vector<double> times = line.times();
  // Segment 10 (in the cruise) in 80% of its time: joint 1 (0.05 per 0.1 path) binds.
  const double cut = 0.2 * (times[11] - times[10]);
  for (std::size_t i = 11; i < times.size(); ++i) times[i] -= cut;
  const auto violation = checkTiming(dense.path, times, dense.limits);
  ASSERT_TRUE(violation);
  EXPECT_EQ(violation->segment, 10u);
  EXPECT_EQ(violation->variable, 1);
  EXPECT_NE(violation->what.find("j1: mean velocity"), std::string::npos) << violation->what;
}

TEST(CheckTiming, RefusesTimesThatDoNotStartAtZeroGoBackOrDoNotMatch) {
  const MotionLimits l = limits({1.0}, {1.0});
  const Path path{q({0.0}), q({1.0}), q({0.0})};
  EXPECT_TRUE(checkTiming(path, {0.5, 3.0, 6.0}, l));
  EXPECT_TRUE(checkTiming(path, {0.0, 3.0, 2.0}, l));
  EXPECT_TRUE(checkTiming(path, {0.0, 3.0}, l));
  const auto instant = checkTiming(path, {0.0, 0.0, 4.0}, l);
  ASSERT_TRUE(instant);
  EXPECT_NE(instant->what.find("no time"), std::string::npos) << instant->what;
  EXPECT_FALSE(checkTiming(path, {0.0, 3.0, 6.0}, l));
  EXPECT_FALSE(checkTiming({q({0.0})}, {0.0}, l));
  EXPECT_FALSE(checkTiming({}, {}, l));
}

TEST(CheckTiming, CatchesARestToRestMoveThatNeedsMoreAccelerationThanAllowed) {
  // Mean velocity 0.8 of 1.0 is fine, but from rest to rest over 0.8 m in 1 s needs
  // a >= 3.2 (triangle) where 1.0 is allowed.
  const auto violation = checkTiming({q({0.0}), q({0.8})}, {0.0, 1.0}, limits({1.0}, {1.0}));
  ASSERT_TRUE(violation);
  EXPECT_EQ(violation->variable, 0);
  EXPECT_NE(violation->what.find("rest to rest"), std::string::npos) << violation->what;
}

}  // namespace
}  // namespace refinery
