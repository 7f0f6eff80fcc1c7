#pragma once
/// @file
/// A point in time by which work must end. Passed by value into every planner call.

#include <chrono>
#include <limits>

namespace refinery {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  /// A deadline that never expires.
  static Deadline never() { return Deadline(Clock::time_point::max()); }
  /// A deadline `seconds` from now; a non-positive or infinite value means never.
  static Deadline in(double seconds);
  static Deadline at(Clock::time_point when) { return Deadline(when); }

  bool expired() const { return when_ != Clock::time_point::max() && Clock::now() >= when_; }
  bool isNever() const { return when_ == Clock::time_point::max(); }
  /// Seconds left (0 when expired, +infinity for never()).
  double remainingSeconds() const;
  /// The earlier of this deadline and one `seconds` from now.
  Deadline capped(double seconds) const;
  Clock::time_point when() const { return when_; }

 private:
  explicit Deadline(Clock::time_point when) : when_(when) {}
  Clock::time_point when_;
};

}  // namespace refinery
